// Checkpoints of `formflight render` (see render_checkpoint.hpp).
#include "app/frames/render_checkpoint.hpp"

#include <vector>

#include "app/io/checkpoint.hpp"

namespace ff {

namespace {

// As their option words ("auto", "on", "off"), so that a checkpoint reads as the command line did.
void write_layers(StateWriter& w, const render::ViewLayers& layers) {
  w.text(render::orbit_rings_name(layers.orbit_rings));
  for (const render::ViewSwitch& s : render::view_switches()) w.text(render::on_off(layers.*s.layer));
}

render::ViewLayers read_layers(StateReader& r) {
  render::ViewLayers layers;
  const std::string rings = r.text();
  const std::optional<render::OrbitRings> named = render::orbit_rings_named(rings);
  if (!named) throw CheckpointError("the checkpoint names no orbit-rings setting: '" + rings + "'");
  layers.orbit_rings = *named;
  for (const render::ViewSwitch& s : render::view_switches()) {
    const std::string word = r.text();
    if (word != "on" && word != "off")
      throw CheckpointError(std::string("the checkpoint's ") + s.word + " is '" + word + "', not on or off");
    layers.*s.layer = word == "on";
  }
  return layers;
}

}  // namespace

std::uint64_t render_input_hash(const std::filesystem::path& scenario_path, const SimulationSetup& setup) {
  std::vector<std::filesystem::path> files = {scenario_path};
  if (!setup.gravity.field_path.empty()) files.emplace_back(setup.gravity.field_path);
  return checkpoint_input_hash(files);
}

void write_render_checkpoint(const std::filesystem::path& out_dir, const RenderCheckpointState& state,
                             std::uint64_t input_hash) {
  const RenderCheckpointOptions& o = state.options;
  write_frames_checkpoint(out_dir, "render", input_hash, o.scenario_path, state.frames, [&](StateWriter& w) {
    w.text(o.scenario_path);
    w.text(o.size);
    w.i64(o.fps);
    w.i64(o.frames);
    w.f64(o.time_per_frame_tu);
    w.text(o.layout);
    w.text(o.hill_centre);
    w.text(o.camera);
    w.text(o.gl);
    w.flag(o.no_overlay);
    w.text(o.frames_dir);
    w.text(o.timeseries);
    write_layers(w, o.layers);
  });
}

RenderCheckpointState read_render_checkpoint(const std::filesystem::path& out_dir, std::uint64_t& input_hash) {
  RenderCheckpointState state;
  RenderCheckpointOptions& o = state.options;
  state.frames = read_frames_checkpoint(out_dir, "render", input_hash, [&](StateReader& r) {
    o.scenario_path = r.text();
    o.size = r.text();
    o.fps = r.i64();
    o.frames = r.i64();
    o.time_per_frame_tu = r.f64();
    o.layout = r.text();
    o.hill_centre = r.text();
    o.camera = r.text();
    o.gl = r.text();
    o.no_overlay = r.flag();
    o.frames_dir = r.text();
    o.timeseries = r.text();
    o.layers = read_layers(r);
  });
  return state;
}

}  // namespace ff
