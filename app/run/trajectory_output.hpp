#pragma once
// The trajectory files of `formflight run` and `formflight export` (docs/INTERCHANGE.md; the
// options are added by app/cli/trajectory_options.hpp):
//   --oem FILE [--oem-frame GCRF|EME2000|ITRF] [--oem-version 2.0|1.0]
//   --czml FILE [--czml-error-km KM]
//   --keep-trajectory (run only): DIR/trajectory.oem, the GCRF OEM from which `formflight export
//     DIR` writes any of the files later.
// A run keeps its sampled states in memory only when one of them was asked for. Each file is
// written atomically (app/io/atomic_file.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "app/interchange/trajectory.hpp"
#include "app/interchange/trajectory_oem.hpp"
#include "sim/model_config.hpp"

namespace ff {

inline constexpr const char* kKeptTrajectoryName = "trajectory.oem";
// The header comment that carries the exact scenario epoch (t = 0), followed by an ISO TT date.
inline constexpr const char* kEpochCommentPrefix = "scenario epoch (t = 0): ";

struct TrajectoryOutputOptions {
  std::string oem_path;
  std::string oem_frame = "GCRF";
  std::string oem_version = "2.0";
  std::string czml_path;
  double czml_error_km = 0.1;
  bool keep = false;

  bool any() const { return !oem_path.empty() || !czml_path.empty() || keep; }
};

// The frame of an --oem-frame name (GCRF, EME2000, ITRF).
OemFrame oem_frame_named(const std::string& name);

// Throws std::invalid_argument naming the option when an output's folder does not exist, or for a
// bad SOURCE_DATE_EPOCH (checked before a long run, not after).
void check_trajectory_outputs(const TrajectoryOutputOptions& options);

// "R12 = ..., coupling, thrusters" of a thrust set-up, for the comments.
std::string thrust_law(const ThrustConfig& thrust);

// The header comments of the files: title, model, thrust law, tool version.
std::vector<std::string> trajectory_comments(const std::string& title, const std::string& model,
                                             const std::string& thrust_law);

// Writes the files asked for (the kept OEM into keep_dir) from a whole trajectory, as `formflight
// export` does; a run makes the same files as it goes (trajectory_recorder.hpp). Throws IoError, std::invalid_argument
// (SOURCE_DATE_EPOCH). Returns the paths written.
std::vector<std::filesystem::path> write_trajectory_files(const Trajectory& trajectory,
                                                          const TrajectoryOutputOptions& options,
                                                          const std::vector<std::string>& comments,
                                                          const std::string& title,
                                                          const std::filesystem::path& keep_dir);

}  // namespace ff
