#include "render/scale_bar.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ff::render {

double nice_length_at_most(double max_length) {
  if (!(max_length > 0.0) || !std::isfinite(max_length))
    throw std::invalid_argument("nice_length_at_most needs a positive finite length");
  const double decade = std::pow(10.0, std::floor(std::log10(max_length)));
  // log10 may round across a decade boundary; the loop corrects by one step either way.
  for (double d = decade * 10.0; d >= decade * 0.1; d /= 10.0)
    for (double m : {5.0, 2.0, 1.0})
      if (m * d <= max_length * (1.0 + 1e-12)) return m * d;
  return decade;
}

std::string format_km(double km) {
  char text[48];
  if (km >= 1.0) std::snprintf(text, sizeof text, "%.0f km", km);
  else std::snprintf(text, sizeof text, "%.3g km", km);
  return text;
}

}  // namespace ff::render
