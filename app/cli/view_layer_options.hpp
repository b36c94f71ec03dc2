#pragma once
// The layer options of the commands that draw frames: --orbit-rings auto|on|off and one
// `--WORD on|off` per render::view_switches() entry.
#include <CLI/CLI.hpp>

#include "render/render_settings.hpp"

namespace ff {

// Adds the options to `command`; they write into `layers` (whose values are the defaults shown).
void add_view_layer_options(CLI::App& command, render::ViewLayers& layers);

}  // namespace ff
