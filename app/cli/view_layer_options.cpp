#include "app/cli/view_layer_options.hpp"

#include <string>

namespace ff {

void add_view_layer_options(CLI::App& command, render::ViewLayers& layers) {
  command
      .add_option_function<std::string>(
          "--orbit-rings",
          [&layers](const std::string& word) {
            layers.orbit_rings = render::orbit_rings_named(word).value_or(render::OrbitRings::automatic);
          },
          "each satellite's osculating orbit as a ring: auto (when a frame spans more than 5 % of an orbit) | on | "
          "off")
      ->default_str(render::orbit_rings_name(layers.orbit_rings))
      ->check(CLI::IsMember({"auto", "on", "off"}));
  for (const render::ViewSwitch& s : render::view_switches()) {
    bool& layer = layers.*s.layer;
    command
        .add_option_function<std::string>(
            std::string("--") + s.word, [&layer](const std::string& word) { layer = word == "on"; },
            std::string(s.what) + ": on | off")
        ->default_str(render::on_off(layer))
        ->check(CLI::IsMember({"on", "off"}));
  }
}

}  // namespace ff
