#include "render/star_field.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/units.hpp"

namespace ff::render {

namespace {

// The next blank-separated number of `line` from `at`, or the error text with its column.
double number_at(const std::string& line, std::size_t& at, const std::string& where, const char* what, double low,
                 double high) {
  while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
  const std::size_t column = at + 1;
  double value = 0.0;
  const auto [end, error] = std::from_chars(line.data() + at, line.data() + line.size(), value);
  if (error != std::errc{} || !std::isfinite(value) || value < low || value > high)
    throw std::runtime_error(where + ":" + std::to_string(column) + ": expected the " + what + " (" +
                             std::to_string(low).substr(0, std::to_string(low).find('.')) + " to " +
                             std::to_string(high).substr(0, std::to_string(high).find('.')) + ")");
  at = static_cast<std::size_t>(end - line.data());
  return value;
}

}  // namespace

std::vector<Star> read_star_catalogue(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ":1:1: cannot read the star catalogue");
  std::vector<Star> stars;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    std::size_t at = 0;
    const double dec = number_at(line, at, where, "declination in degrees", -90.0, 90.0) * units::deg;
    const double ra = number_at(line, at, where, "right ascension in hours", 0.0, 24.0) * (units::pi / 12.0);
    const double magnitude = number_at(line, at, where, "visual magnitude", -2.0, 16.0);
    stars.push_back({Vec3(std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)), magnitude});
  }
  return stars;
}

StarLook star_look(double magnitude) {
  // Relative flux against a magnitude 1 star, compressed (a square root of the flux, as the eye
  // and a photograph compress it) so that the faint stars still show: m = 1 gives 1, m = 6 0.1.
  const double flux = std::pow(10.0, -0.4 * (magnitude - 1.0));
  const double shown = std::sqrt(flux);
  return {static_cast<float>(std::clamp(0.7 + 1.1 * shown, 0.7, 2.6)),
          static_cast<float>(std::clamp(0.12 + 0.88 * shown, 0.12, 1.0))};
}

StarField::StarField(const GlApi& gl, const std::vector<Star>& stars) : mesh_(gl, {3, 2}) {
  std::vector<float> vertices;
  vertices.reserve(stars.size() * 5);
  for (const Star& s : stars) {
    if (s.magnitude > kLimitingMagnitude) continue;
    const StarLook look = star_look(s.magnitude);
    vertices.insert(vertices.end(), {static_cast<float>(s.direction.x()), static_cast<float>(s.direction.y()),
                                     static_cast<float>(s.direction.z()), look.radius_px, look.brightness});
  }
  count_ = static_cast<int>(vertices.size() / 5);
  if (count_ > 0) mesh_.upload(vertices, GL_STATIC_DRAW);
}

void StarField::draw(const ShaderProgram& program, const glm::mat4& view_projection, glm::vec2 viewport_px,
                     float scale) const {
  if (count_ == 0) return;
  program.use_with_view(view_projection, viewport_px);
  program.gl().Uniform1f(program.uniform("scale"), scale);
  mesh_.draw(GL_POINTS, 0, count_);
}

}  // namespace ff::render
