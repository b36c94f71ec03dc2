#pragma once
// Deterministic, exact number text: the shortest decimal that reads back to the same double
// (std::to_chars), independent of the locale. Non-finite values print as "nan", "inf", "-inf".
#include <string>

namespace ff {

std::string format_number(double value);
// Appends format_number(value) to out without a temporary string.
void append_number(std::string& out, double value);

}  // namespace ff
