#pragma once
// The number texts of the CZML writer (czml_writer.hpp). Cesium reads any JSON number; the writer
// wants short, deterministic ones, fast enough that formatting a 9 MB document is not the end of a
// run's cost: append_metres and append_fixed4 give exactly the text of the general routines below
// them, by integer formatting wherever that is certain, and fall back to the general routine
// elsewhere (tests/app/interchange/test_czml_numbers.cpp compares them on millions of values).
#include <string>

namespace ff::czml {

// The shortest decimal that reads back to x (std::to_chars).
void append_shortest(std::string& out, double x);
// x with at most `decimals` digits after the point, trailing zeros and the point dropped when
// not needed, "-0" written "0".
void append_fixed(std::string& out, double x, int decimals);
// append_shortest of a whole number (a position rounded to 1 m).
void append_metres(std::string& out, double x);
// append_fixed(x, 4) (a velocity to 0.1 mm/s).
void append_fixed4(std::string& out, double x);

}  // namespace ff::czml
