// `formflight render` with and without the overlay: a --no-overlay frame is exactly the
// renderer's frame, and the default frame is exactly the renderer's frame with the overlay drawn
// over it (both rebuilt here in-process from the same scenario's first snapshot).
#include <gtest/gtest.h>

#include <cstring>

#include "app/frames/snapshot_producer.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "support/process_runner.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

const std::string kScenario =
    "title = \"overlay test\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\n"
    "[formation]\nsatellites = 3\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
    "[run]\nduration_tu = 5.5\nsample_tu = 0.5\n";
constexpr int width = 320, height = 180, fps = 30;

bool same_pixels(const RgbaImage& a, const RgbaImage& b) {
  return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size()) == 0;
}

// Frame 0 of a one-frame render, made here: the scenario's initial snapshot, drawn by the renderer
// and, when asked, the overlay (with the command's time-scale: the whole run in one frame).
RgbaImage frame_zero_in_process(const std::filesystem::path& scenario_file, bool with_overlay) {
  const Scenario scenario = load_scenario(scenario_file, asset_directory());
  SnapshotProducer producer(simulation_setup(scenario), scenario.run.duration_tu, 1, 1);
  const Snapshot snapshot = *producer.next();
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  RenderSettings settings;
  settings.width_px = width;
  settings.height_px = height;
  FrameRenderer renderer(*context, settings, default_render_assets());
  renderer.push(snapshot);
  renderer.draw();
  if (with_overlay) {
    Overlay overlay(*context, OverlaySettings{width, height, fps, scenario.run.duration_tu * units::time_unit_s * fps},
                    default_render_assets());
    overlay.set_area(renderer.view_rect(), renderer.hill_panel_rect());  // as the command does
    overlay.push(snapshot);
    EXPECT_FALSE(overlay.draw(renderer.framebuffer()).has_value());
  }
  RgbaImage image{width, height, {}};
  renderer.read_rgba(image.rgba);
  return image;
}

RgbaImage render_frame_zero(const ff::test::TempDir& dir, const std::string& extra) {
  const auto out = dir / ("frames" + std::to_string(extra.size()));
  const auto r = ff::test::run_formflight("render '" + (dir / "s.toml").string() + "' --out '" + out.string() +
                                          "' --frames 1 --fps 30 --size 320x180 --gl osmesa --quiet " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_image(out / "frame_000000.png");
}

TEST(OverlayCommand, NoOverlayFrameIsTheRenderersFrameAndTheDefaultHasTheOverlay) {
  ff::test::TempDir dir;
  ff::test::write_text(dir / "s.toml", kScenario);
  const RgbaImage without = render_frame_zero(dir, "--no-overlay");
  const RgbaImage with = render_frame_zero(dir, "");
  const RgbaImage renderer_only = frame_zero_in_process(dir / "s.toml", false);
  const RgbaImage renderer_and_overlay = frame_zero_in_process(dir / "s.toml", true);
  EXPECT_TRUE(same_pixels(without, renderer_only));
  EXPECT_TRUE(same_pixels(with, renderer_and_overlay));
  // Designed to fail: the same comparison tells the two apart (the overlay is really drawn).
  EXPECT_FALSE(same_pixels(with, renderer_only));
  std::printf("overlay vs no overlay: worst tile RMS %.1f levels\n", worst_tile_rms(with, without));
}

}  // namespace
}  // namespace ff::render::test
