#include "app/scenario.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "app/scenario_sections.hpp"

namespace ff {

Scenario parse_scenario(std::string_view text, const std::string& source_name, const std::filesystem::path& base_dir,
                        const std::filesystem::path& asset_dir) {
  using namespace scenario_toml;
  const Source source(source_name);
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    source.fail(position_of(e.source().begin), std::string(e.description()));
  }
  return read_scenario(root, source_name, base_dir, asset_dir);
}

Scenario read_scenario(const toml::table& root, const std::string& source_name, const std::filesystem::path& base_dir,
                       const std::filesystem::path& asset_dir) {
  using namespace scenario_toml;
  const Source source(source_name);
  const TableReader top(source, root, "", Position{},
                        {"title", "model", "thrust", "formation", "satellite", "integrator", "run", "schedule"});
  Scenario s;
  const auto title = top.string("title");
  if (!title) top.fail_header("missing required key 'title' (a one-line description of the scenario)");
  if (title->empty()) top.fail("title", "must not be empty");
  s.title = *title;

  s.formation = read_formation(source, top.table("formation"));
  if (const toml::node* satellites = top.find("satellite")) {
    s.overrides = read_satellites(source, source.array(*satellites, "satellite ([[satellite]] tables)"), s.formation);
  }
  s.gravity = read_model(source, top.table("model"), base_dir, asset_dir, s.field_name);
  s.thrust = read_thrust(source, top.table("thrust"), s.formation.satellites);
  s.integrator = read_integrator(source, top.table("integrator"));
  s.run = read_run(source, top.table("run"));
  if (const toml::node* schedule = top.find("schedule"))
    s.schedule = read_schedule(source, source.array(*schedule, "schedule ([[schedule]] tables)"),
                               s.formation.satellites, s.run.duration_tu);
  return s;
}

Scenario load_scenario(const std::filesystem::path& file, const std::filesystem::path& asset_dir) {
  std::error_code error;
  std::ifstream in;
  if (std::filesystem::is_regular_file(file, error)) in.open(file, std::ios::binary);
  if (!in.is_open()) throw ScenarioError(file.string(), 1, 1, "cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file.string(), 1, 1, "cannot read the scenario file");
  const std::filesystem::path base_dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  Scenario s = parse_scenario(text.str(), file.string(), base_dir, asset_dir);
  s.path = file;
  return s;
}

}  // namespace ff
