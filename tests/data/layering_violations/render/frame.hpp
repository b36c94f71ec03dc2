#pragma once
#include "sim/orbit.hpp"
