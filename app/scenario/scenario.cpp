#include "app/scenario/scenario.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "app/scenario/scenario_sections.hpp"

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
  // Each table is read on its own, so that the mistakes of every table are reported together;
  // a table that cannot be read keeps its defaults for the tables read after it.
  Scenario s;
  try {
    const TableReader top(source, root, "", Position{},
                          {"title", "model", "thrust", "formation", "satellite", "integrator", "run", "schedule"});
    source.attempt([&] {
      const auto title = top.string("title");
      if (!title) top.fail_header("missing required key 'title' (a one-line description of the scenario)");
      if (title->empty()) top.fail("title", "must not be empty");
      s.title = *title;
    });
    source.attempt([&] { s.formation = read_formation(source, top.table("formation")); });
    // The model first: satellites started from an OEM need its epoch.
    const bool model_read =
        source.attempt([&] { s.gravity = read_model(source, top.table("model"), base_dir, asset_dir, s.field_name); });
    source.attempt([&] {
      if (const toml::node* satellites = top.find("satellite")) {
        s.overrides = read_satellites(source, source.array(*satellites, "satellite ([[satellite]] tables)"),
                                      s.formation, s.gravity.epoch, base_dir);
      }
    });
    source.attempt([&] { s.thrust = read_thrust(source, top.table("thrust"), s.formation.satellites); });
    source.attempt([&] { s.integrator = read_integrator(source, top.table("integrator")); });
    const bool run_read = source.attempt([&] { s.run = read_run(source, top.table("run")); });
    if (model_read && run_read) {
      source.attempt([&] { check_run_within_ephemerides(source, top.table("run"), s.gravity, s.run); });
    }
    if (run_read) {
      source.attempt([&] {
        if (const toml::node* schedule = top.find("schedule"))
          s.schedule = read_schedule(source, source.array(*schedule, "schedule ([[schedule]] tables)"),
                                     s.formation.satellites, s.run.duration_tu);
      });
    }
  } catch (const Source::FollowOnError&) {
    // Only ever thrown after an error was recorded.
  }
  source.throw_if_errors();
  return s;
}

namespace {

// Why `file` cannot be opened for reading, or "" when it can be.
std::string why_not_readable(const std::filesystem::path& file, std::ifstream& in) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "it is a directory";
  if (!std::filesystem::is_regular_file(status)) return "not a regular file";
  errno = 0;
  in.open(file, std::ios::binary);
  if (in.is_open()) return {};
  return errno == EACCES ? "permission denied" : errno != 0 ? std::strerror(errno) : "cannot be opened";
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file, const std::filesystem::path& asset_dir) {
  std::ifstream in;
  // A problem of the file as a whole belongs to no line (ScenarioError with line 0).
  if (const std::string why = why_not_readable(file, in); !why.empty())
    throw ScenarioError(file.string(), 0, 0, "cannot open the scenario file: " + why);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file.string(), 0, 0, "cannot read the scenario file");
  const std::filesystem::path base_dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  Scenario s = parse_scenario(text.str(), file.string(), base_dir, asset_dir);
  s.path = file;
  return s;
}

}  // namespace ff
