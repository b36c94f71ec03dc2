// Checkpoints of `formflight render` (see render_checkpoint.hpp).
#include "app/frames/render_checkpoint.hpp"

#include <vector>

#include "app/io/checkpoint.hpp"

namespace ff {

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
    w.text(o.orbit_rings);
    w.text(o.night_lights);
    w.text(o.stars);
    w.text(o.labels);
    w.text(o.links);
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
    o.orbit_rings = r.text();
    o.night_lights = r.text();
    o.stars = r.text();
    o.labels = r.text();
    o.links = r.text();
  });
  return state;
}

}  // namespace ff
