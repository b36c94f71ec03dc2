#pragma once
// The trajectory-file options of `formflight run` and `formflight export`.
#include <CLI/CLI.hpp>

#include "app/run/trajectory_output.hpp"

namespace ff {

// Adds --oem, --oem-frame, --oem-version, --czml, --czml-error-km (and --keep-trajectory when
// with_keep) to a command.
void add_trajectory_options(CLI::App& command, TrajectoryOutputOptions& options, bool with_keep);

}  // namespace ff
