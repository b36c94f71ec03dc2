#pragma once
// A sim header that includes the renderer: a layer above it.
#include "render/frame.hpp"
