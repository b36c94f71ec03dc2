// An io file that includes a sibling it does not list.
#include "app/scenario/reader.hpp"
#include "sim/orbit.hpp"
