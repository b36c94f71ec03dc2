// [model]: the gravity model, the gravity field file, third bodies and the epoch.
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "app/scenario/scenario_sections.hpp"
#include "sim/ephemeris/ephemeris.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/gravity/gravity_field.hpp"

namespace ff::scenario_toml {

namespace {

const char* const kDefaultField = "egm96_to36";
// Caps that keep the integers in range; real fields go to degree 2190 (EGM2008) and beyond.
constexpr int kMaxDegree = 100000;

// TT epochs go through sim/epoch (ERFA eraDtf2d); its message names the bad field.
Epoch epoch_from_text(const TableReader& t, const std::string& text) {
  Epoch epoch;
  try {
    epoch = parse_epoch(text);
  } catch (const std::invalid_argument& e) {
    t.fail("epoch", e.what());
  }
  if (!within_ephemeris_range(epoch)) {
    t.fail("epoch", "year " + text.substr(0, 4) + " is outside " + std::to_string(kEphemerisFirstYear) + ".." +
                        std::to_string(kEphemerisLastYear) + " (the validity of the Sun and Moon ephemerides)");
  }
  return epoch;
}

Epoch read_epoch(const TableReader& t) {
  const toml::node* node = t.find("epoch");
  if (node == nullptr) return Epoch{};
  if (const auto* s = node->as_string()) return epoch_from_text(t, s->get());
  if (const auto* dt = node->as_date_time()) {
    const toml::date_time& v = dt->get();
    if (v.offset) t.fail("epoch", "TT has no time-zone offset; write the date-time without one");
    char text[48];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%09u", static_cast<int>(v.date.year),
                  static_cast<int>(v.date.month), static_cast<int>(v.date.day), static_cast<int>(v.time.hour),
                  static_cast<int>(v.time.minute), static_cast<int>(v.time.second),
                  static_cast<unsigned>(v.time.nanosecond));
    return epoch_from_text(t, text);
  }
  t.fail("epoch", "expected a date-time string \"YYYY-MM-DDTHH:MM:SS[.fff]\" (TT)");
}

void read_third_bodies(const TableReader& t, GravityConfig& g) {
  const toml::array* bodies = t.array("third_bodies");
  if (bodies == nullptr) return;
  for (std::size_t k = 0; k < bodies->size(); ++k) {
    const toml::node& node = (*bodies)[k];
    const std::string body = t.source().string(node, t.qualified("third_bodies") + "[" + std::to_string(k) + "]");
    bool* flag = body == "sun" ? &g.sun : body == "moon" ? &g.moon : nullptr;
    if (flag == nullptr)
      t.source().fail(node, "model.third_bodies: unknown body \"" + body + "\"; valid: \"sun\", \"moon\"");
    if (*flag) t.source().fail(node, "model.third_bodies: \"" + body + "\" is listed twice");
    *flag = true;
  }
}

void read_harmonics(const TableReader& t, const std::filesystem::path& base_dir, const std::filesystem::path& asset_dir,
                    GravityConfig& g, std::string& field_name) {
  field_name = t.string("field").value_or(kDefaultField);
  if (field_name.empty()) t.fail("field", "must name a gravity field or a .gfc file");
  g.field_path = resolve_field_path(field_name, base_dir, asset_dir).string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(g.field_path, error)) {
    const std::string where = t.has("field") ? "" : " (the default field; set model.field)";
    t.fail(t.has("field") ? "field" : "gravity", "gravity field file not found: " + g.field_path + where);
  }
  const int degree = t.integer_in("degree", 0, kMaxDegree).value_or(g.degree);
  const int order = t.integer_in("order", 0, kMaxDegree).value_or(degree);
  // The whole file is validated here, so a broken field is a scenario error before anything runs.
  int field_degree = 0;
  try {
    field_degree = read_gfc(g.field_path).max_degree;
  } catch (const GfcError& e) {
    throw ScenarioError(e.file(), e.line(), e.column(), e.message());
  }
  check_degree_and_order(t, degree, order, field_degree);
  g.degree = degree;
  g.order = order;
}

}  // namespace

std::filesystem::path resolve_field_path(const std::string& field, const std::filesystem::path& base_dir,
                                         const std::filesystem::path& asset_dir) {
  const bool is_path = field.find('/') != std::string::npos || field.ends_with(".gfc");
  if (is_path) return (base_dir / field).lexically_normal();
  return (asset_dir / "gravity" / (field + ".gfc")).lexically_normal();
}

void check_degree_and_order(const TableReader& model, int degree, int order, std::optional<int> field_max_degree) {
  if (degree < 2) {
    model.fail("degree", "must be at least 2 (degrees 0 and 1 are the point mass and a centre-of-mass offset), got " +
                             std::to_string(degree));
  }
  if (field_max_degree && degree > *field_max_degree) {
    model.fail("degree", std::to_string(degree) + " exceeds the field file's maximum degree " +
                             std::to_string(*field_max_degree));
  }
  if (order > degree) {
    model.fail(model.has("order") ? "order" : "degree",
               "order " + std::to_string(order) + " exceeds degree " + std::to_string(degree));
  }
}

GravityConfig read_model(const Source& source, const toml::table* table, const std::filesystem::path& base_dir,
                         const std::filesystem::path& asset_dir, std::string& field_name) {
  const TableReader t(source, table_or_empty(table), "model", header_of(table),
                      {"gravity", "field", "degree", "order", "earth_rotation", "third_bodies", "epoch"});
  GravityConfig g;
  const bool kind_read = source.attempt([&] {
    if (const auto kind = t.string("gravity")) {
      if (*kind == "point") {
        g.kind = GravityKind::point;
      } else if (*kind == "j2") {
        g.kind = GravityKind::j2;
      } else if (*kind == "harmonics") {
        g.kind = GravityKind::harmonics;
      } else {
        t.fail("gravity", "unknown gravity model \"" + *kind + "\"; valid: \"point\", \"j2\", \"harmonics\"");
      }
    }
  });
  field_name.clear();
  // A field given with "point" or "j2" is read and checked too: the run does not use it, but a
  // replay (`set gravity harmonics`) or the overlay can switch to it.
  const bool names_a_field = t.has("field") || t.has("degree") || t.has("order");
  if (kind_read && (g.kind == GravityKind::harmonics || names_a_field)) {
    source.attempt([&] { read_harmonics(t, base_dir, asset_dir, g, field_name); });
  }
  g.earth_rotation = t.boolean("earth_rotation").value_or(g.earth_rotation);
  source.attempt([&] { read_third_bodies(t, g); });
  g.epoch = read_epoch(t);
  return g;
}

}  // namespace ff::scenario_toml
