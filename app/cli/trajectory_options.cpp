#include "app/cli/trajectory_options.hpp"

#include <string>

namespace ff {

void add_trajectory_options(CLI::App& command, TrajectoryOutputOptions& o, bool with_keep) {
  command.add_option("--oem", o.oem_path, "write the trajectory as a CCSDS OEM (KVN) to FILE");
  command.add_option("--oem-frame", o.oem_frame, "REF_FRAME of the OEM")
      ->capture_default_str()
      ->check(CLI::IsMember({"GCRF", "EME2000", "ITRF"}));
  command.add_option("--oem-version", o.oem_version, "CCSDS_OEM_VERS of the OEM")
      ->capture_default_str()
      ->check(CLI::IsMember({"2.0", "1.0"}));
  command.add_option("--czml", o.czml_path, "write the trajectory as CZML (Cesium) to FILE");
  command.add_option("--czml-error-km", o.czml_error_km, "largest position error of the CZML's downsampling, km")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1e4));
  if (with_keep) {
    command.add_flag("--keep-trajectory", o.keep,
                     std::string("keep the trajectory in DIR/") + kKeptTrajectoryName + " for formflight export");
  }
}

}  // namespace ff
