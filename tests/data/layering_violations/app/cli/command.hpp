#pragma once
#include "app/scenario/reader.hpp"
#include "render/frame.hpp"
