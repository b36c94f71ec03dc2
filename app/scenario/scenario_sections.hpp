#pragma once
// The scenario parser, one function per table (private to app/scenario*.cpp and its tests).
// Each function declares the valid keys of its table, applies the defaults documented in
// docs/SCENARIOS.md and throws ScenarioError at the offending value. `table` is nullptr when
// the table is absent from the file (then every key takes its default).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/scenario/toml_reader.hpp"

namespace ff::scenario_toml {

// [formation]: the paper's recipe.
FormationRecipe read_formation(const Source& source, const toml::table* table);
// [[satellite]] tables, validated against the recipe (indices 1..N, each at most once). A table
// with `oem` (a path relative to base_dir) starts its satellite from the OEM's `oem_object` at
// the scenario epoch.
std::vector<SatelliteOverride> read_satellites(const Source& source, const toml::array& satellites,
                                               const FormationRecipe& recipe, const Epoch& epoch,
                                               const std::filesystem::path& base_dir);

// [model]. field_name receives the field as written (harmonics only); the resolved path goes
// into GravityConfig::field_path.
GravityConfig read_model(const Source& source, const toml::table* table, const std::filesystem::path& base_dir,
                         const std::filesystem::path& asset_dir, std::string& field_name);
// Where a field name resolves: a bare name to asset_dir/gravity/NAME.gfc, anything containing
// a '/' or ending in ".gfc" to a path relative to base_dir (absolute paths stay as they are).
std::filesystem::path resolve_field_path(const std::string& field, const std::filesystem::path& base_dir,
                                         const std::filesystem::path& asset_dir);
// The degree/order check of [model] (`model` must declare the keys "degree" and "order"):
// 2 <= degree, 0 <= order <= degree, and degree <= field_max_degree when the field file's own
// maximum degree is known. HOOK: read_model passes std::nullopt for field_max_degree until the
// .gfc reader (sim/gravity_field) can report the file's degree; then pass it there.
void check_degree_and_order(const TableReader& model, int degree, int order, std::optional<int> field_max_degree);

// [thrust], for a formation of `satellites` satellites.
ThrustConfig read_thrust(const Source& source, const toml::table* table, int satellites);

// [integrator] and [run].
IntegratorConfig read_integrator(const Source& source, const toml::table* table);
RunConfig read_run(const Source& source, const toml::table* table);
// With the Sun or the Moon on, the run's end must lie within the ephemerides' range
// (sim/ephemeris/ephemeris.hpp); reported at the duration key of [run].
void check_run_within_ephemerides(const Source& source, const toml::table* run_table, const GravityConfig& gravity,
                                  const RunConfig& run);

// [[schedule]] tables, for a formation of `satellites` satellites and a run of duration_tu.
std::vector<TimedChange> read_schedule(const Source& source, const toml::array& schedule, int satellites,
                                       double duration_tu);

// The table to read: `table` itself, or an empty table (with its header at 1:1) when absent.
const toml::table& table_or_empty(const toml::table* table);
Position header_of(const toml::table* table);

}  // namespace ff::scenario_toml
