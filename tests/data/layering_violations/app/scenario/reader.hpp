#pragma once
#include "app/io/file.hpp"
// A scenario header that includes the command line, the layer on top.
#include "app/cli/command.hpp"
