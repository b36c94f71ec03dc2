#pragma once
// Scenario files (TOML): everything a run needs. The keys are documented in docs/SCENARIOS.md.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "sim/formation.hpp"
#include "sim/model_config.hpp"
#include "sim/parameter_change.hpp"
#include "sim/source_error.hpp"

namespace ff {

struct IntegratorConfig {
  std::string method;  // one of integrator_names(); empty = the default
  double tolerance = 1e-12;
};

struct RunConfig {
  double duration_tu = 3000.0;
  double sample_tu = 0.5;
  // Two satellites closer than this end the run with a collision event; 0: no collision events.
  double min_separation_km = kDefaultMinSeparationKm;
  static constexpr double kDefaultMinSeparationKm = 0.1;
};

struct Scenario {
  std::filesystem::path path;  // the file it was read from (empty for text)
  std::string title;
  std::string field_name;  // harmonics: as written in the file ("egm96_to36" or a path)
  GravityConfig gravity;
  ThrustConfig thrust;
  FormationRecipe formation;
  std::vector<SatelliteOverride> overrides;
  IntegratorConfig integrator;
  RunConfig run;
  std::vector<TimedChange> schedule;  // [[schedule]]: changes at planned times
};

// A user error in a scenario file; what() is "FILE:LINE:COL: message".
class ScenarioError : public SourceError {
 public:
  using SourceError::SourceError;
};

// Reads and validates a scenario. Field names resolve against asset_dir/gravity/NAME.gfc,
// relative paths against the scenario's folder. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file, const std::filesystem::path& asset_dir);
// Same, from text; source_name is used in messages and relative paths resolve against base_dir.
Scenario parse_scenario(std::string_view text, const std::string& source_name, const std::filesystem::path& base_dir,
                        const std::filesystem::path& asset_dir);

// Same, from a parsed document (a campaign edits a base scenario's document and reads each run
// with this, so that a run is exactly what `formflight run` would accept). Values that carry a
// source position are reported there; values without one (inserted by an edit) at 1:1.
Scenario read_scenario(const toml::table& root, const std::string& source_name, const std::filesystem::path& base_dir,
                       const std::filesystem::path& asset_dir);

}  // namespace ff
