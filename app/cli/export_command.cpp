// `formflight export DIR --oem FILE [--oem-frame F] [--oem-version V] [--czml FILE]`: the
// trajectory files of a finished run from the DIR/trajectory.oem it kept (`formflight run
// --keep-trajectory`), without running it again (docs/INTERCHANGE.md).
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/trajectory_options.hpp"
#include "app/interchange/oem_reader.hpp"
#include "app/io/atomic_file.hpp"
#include "app/run/trajectory_output.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

struct ExportOptions {
  std::string run_dir;
  TrajectoryOutputOptions trajectory;
};

int bad_input(const std::string& message) {
  std::fprintf(stderr, "formflight export: %s\n", message.c_str());
  return kExitBadInput;
}

// The run's trajectory from its kept OEM: the epoch from the header comment, the states of the
// segments SAT1..SATN back in paper units (equal to the run's to 1 ulp: km = R_E * 6378.137
// and back), the times from the sample epochs.
Trajectory kept_trajectory(const oem::Message& m, const std::filesystem::path& path,
                           std::vector<std::string>& comments) {
  Trajectory tr;
  bool have_epoch = false;
  for (const std::string& c : m.header_comments) {
    const std::string prefix = kEpochCommentPrefix;
    if (c.rfind(prefix, 0) == 0) {
      std::string iso = c.substr(prefix.size());
      if (iso.size() > 3 && iso.compare(iso.size() - 3, 3, " TT") == 0) iso.resize(iso.size() - 3);
      tr.epoch = parse_epoch(iso);
      have_epoch = true;
    } else {
      comments.push_back(c);
    }
  }
  if (!have_epoch)
    throw oem::OemError(path.string(), 1, 1,
                        "not a kept trajectory: no '" + std::string(kEpochCommentPrefix) + "' comment");
  const std::size_t n = m.segments.size();
  const std::size_t samples = m.segments.front().samples.size();
  for (std::size_t k = 0; k < n; ++k) {
    const oem::Segment& s = m.segments[k];
    if (s.object_name != satellite_object_name(k) || s.ref_frame != "GCRF" || s.samples.size() != samples) {
      throw oem::OemError(path.string(), s.meta_line, 1,
                          "not a kept trajectory: segment " + std::to_string(k + 1) + " must be " +
                              satellite_object_name(k) + " in GCRF with as many samples as the first");
    }
  }
  tr.satellites = n;
  for (std::size_t i = 0; i < samples; ++i) {
    tr.t_tu.push_back(days_between(tr.epoch, m.segments[0].samples[i].epoch) * units::day_tu);
    for (std::size_t k = 0; k < n; ++k) {
      tr.r.push_back(m.segments[k].samples[i].r_km / units::earth_radius_km);
      tr.v.push_back(m.segments[k].samples[i].v_kmps / units::velocity_unit_kmps);
    }
  }
  return tr;
}

int run_export(const ExportOptions& options) {
  if (options.trajectory.oem_path.empty() && options.trajectory.czml_path.empty()) {
    return bad_input("nothing to write: give --oem FILE and/or --czml FILE");
  }
  const std::filesystem::path kept = std::filesystem::path(options.run_dir) / kKeptTrajectoryName;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(kept, ec)) {
    return bad_input(kept.string() + " does not exist (run the scenario with --keep-trajectory)");
  }
  try {
    check_trajectory_outputs(options.trajectory);
    const oem::Message m = oem::read_file(kept);
    std::vector<std::string> comments;
    const Trajectory tr = kept_trajectory(m, kept, comments);
    std::string title;
    if (!comments.empty() && comments.front().rfind("title: ", 0) == 0) title = comments.front().substr(7);
    TrajectoryOutputOptions outputs = options.trajectory;
    outputs.keep = false;
    write_trajectory_files(tr, outputs, comments, title, options.run_dir);
  } catch (const oem::OemError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    return bad_input(e.what());
  } catch (const IoError& e) {
    std::fprintf(stderr, "formflight export: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = root.add_subcommand("export", "write OEM and CZML files from a run folder's kept trajectory");
  cmd->add_option("dir", options->run_dir, "output folder of a run made with --keep-trajectory")->required();
  add_trajectory_options(*cmd, options->trajectory, false);
  cmd->callback([options, &exit_code] { exit_code = run_export(*options); });
}

}  // namespace ff
