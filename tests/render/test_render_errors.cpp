// The renderer's error paths: bad frame sizes and settings, missing or broken shader files,
// missing texture and font (fallbacks with warnings), malformed snapshots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/gl_context.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 160, height = 90;

// Runs f, expects an exception of type E whose message contains every one of `parts`.
template <typename E, typename F>
void expect_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const E& e) {
    const std::string message = e.what();
    for (const auto& part : parts)
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

class RenderErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = make_gl_context(GlBackend::osmesa, width, height).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static RenderSettings small() {
    RenderSettings s;
    s.width_px = width;
    s.height_px = height;
    return s;
  }
  // A copy of the shader folder in a fresh temporary directory.
  static std::filesystem::path copy_of_shaders(const std::string& name) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("formflight_render_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::copy(default_render_assets().shader_dir, dir);
    return dir;
  }
  static GlContext* context_;
};
GlContext* RenderErrors::context_ = nullptr;

TEST_F(RenderErrors, BadContextSizesAreRejected) {
  for (GlBackend backend : {GlBackend::osmesa, GlBackend::automatic}) {
    expect_error<std::invalid_argument>([&] { make_gl_context(backend, 0, 10); }, {"0x10", "must be positive"});
    expect_error<std::invalid_argument>([&] { make_gl_context(backend, 64, -5); }, {"64x-5", "must be positive"});
  }
  const int limit = context_->limits().max_renderbuffer_size;
  std::printf("GL_MAX_RENDERBUFFER_SIZE %d, GL_MAX_VIEWPORT_DIMS %dx%d\n", limit, context_->limits().max_viewport_width,
              context_->limits().max_viewport_height);
  expect_error<std::invalid_argument>([&] { make_gl_context(GlBackend::osmesa, limit + 1, 10); },
                                      {std::to_string(limit + 1) + "x10", "exceeds", "GL_MAX_RENDERBUFFER_SIZE"});
}

TEST_F(RenderErrors, BadRendererSettingsAreRejected) {
  const auto with = [](auto change) {
    RenderSettings s = small();
    change(s);
    return s;
  };
  const RenderAssets assets = default_render_assets();
  const int limit = context_->limits().max_renderbuffer_size;
  expect_error<std::invalid_argument>(
      [&] { FrameRenderer(*context_, with([&](RenderSettings& s) { s.width_px = limit + 1; }), assets); }, {"exceeds"});
  expect_error<std::invalid_argument>(
      [&] { FrameRenderer(*context_, with([](RenderSettings& s) { s.height_px = 0; }), assets); },
      {"must be positive"});
  expect_error<std::invalid_argument>(
      [&] { FrameRenderer(*context_, with([](RenderSettings& s) { s.camera_zoom = 0.0; }), assets); }, {"zoom"});
  expect_error<std::invalid_argument>(
      [&] { FrameRenderer(*context_, with([](RenderSettings& s) { s.camera_fov_y_deg = 180.0; }), assets); },
      {"field of view"});
  expect_error<std::invalid_argument>(
      [&] { FrameRenderer(*context_, with([](RenderSettings& s) { s.trail_length_tu = -1.0; }), assets); },
      {"trail length"});
  expect_error<std::invalid_argument>(
      [&] { FrameRenderer(*context_, with([](RenderSettings& s) { s.msaa_samples = 0; }), assets); }, {"MSAA"});
}

TEST_F(RenderErrors, MissingShaderFileIsNamed) {
  const auto dir = copy_of_shaders("missing");
  std::filesystem::remove(dir / "marker.geom");
  RenderAssets assets = default_render_assets();
  assets.shader_dir = dir;
  expect_error<std::runtime_error>([&] { FrameRenderer(*context_, small(), assets); },
                                   {"cannot read shader file", (dir / "marker.geom").string()});
  assets.shader_dir = "/nonexistent/shaders";
  expect_error<std::runtime_error>([&] { FrameRenderer(*context_, small(), assets); },
                                   {"/nonexistent/shaders/earth.vert"});
  std::filesystem::remove_all(dir);
}

TEST_F(RenderErrors, BrokenShaderIsNamedWithTheCompilerLog) {
  const auto dir = copy_of_shaders("broken");
  std::ofstream(dir / "line.frag") << "#version 330 core\nvoid main() { this is not glsl; }\n";
  RenderAssets assets = default_render_assets();
  assets.shader_dir = dir;
  expect_error<std::runtime_error>([&] { FrameRenderer(*context_, small(), assets); },
                                   {(dir / "line.frag").string(), "does not compile"});
  std::filesystem::remove_all(dir);
}

TEST_F(RenderErrors, MissingTextureFallsBackToTheProceduralGlobe) {
  RenderAssets assets = default_render_assets();
  assets.earth_texture = "/nonexistent/earth.jpg";
  RenderSettings s = small();
  s.camera_target = CameraTarget::earth;
  FrameRenderer renderer(*context_, s, assets);
  ASSERT_EQ(renderer.warnings().size(), 1u);
  EXPECT_NE(renderer.warnings()[0].find("/nonexistent/earth.jpg"), std::string::npos) << renderer.warnings()[0];
  EXPECT_NE(renderer.warnings()[0].find("procedural"), std::string::npos) << renderer.warnings()[0];
  Snapshot snapshot = formation_snapshot(20.0);
  renderer.push(snapshot);
  const RgbaImage image = render(renderer);
  // The lit globe is ocean blue: at the point facing the camera, blue dominates.
  const Vec3 facing(std::cos(70.0 * units::deg) * std::cos(20.0 * units::deg),
                    std::sin(70.0 * units::deg) * std::cos(20.0 * units::deg), std::sin(20.0 * units::deg));
  snapshot.sun_direction = facing;
  renderer.push(snapshot);
  const RgbaImage lit = render(renderer);
  const auto p = renderer.project(facing);
  ASSERT_TRUE(p.has_value());
  const std::uint8_t* c =
      lit.rgba.data() + (static_cast<std::size_t>(p->y()) * width + static_cast<std::size_t>(p->x())) * 4;
  EXPECT_GT(c[2], c[0] + 40);
  EXPECT_GT(c[2], c[1]);
  EXPECT_EQ(image.rgba.size(), lit.rgba.size());
}

TEST_F(RenderErrors, MissingFontDrawsNoLabels) {
  RenderAssets assets = default_render_assets();
  assets.font = "/nonexistent/font.ttf";
  FrameRenderer without(*context_, small(), assets);
  ASSERT_EQ(without.warnings().size(), 1u);
  EXPECT_NE(without.warnings()[0].find("/nonexistent/font.ttf"), std::string::npos) << without.warnings()[0];
  EXPECT_NE(without.warnings()[0].find("without labels"), std::string::npos) << without.warnings()[0];
  FrameRenderer with(*context_, small(), default_render_assets());
  const Snapshot snapshot = formation_snapshot(20.0);
  without.push(snapshot);
  with.push(snapshot);
  // The time label's corner: text with the font, only background without.
  const auto bright_in_corner = [](const RgbaImage& image) {
    int bright = 0;
    for (int y = 0; y < 14; ++y)
      for (int x = 0; x < 50; ++x)
        if (image.rgba[(static_cast<std::size_t>(y) * width + x) * 4] > 150) ++bright;
    return bright;
  };
  EXPECT_GT(bright_in_corner(render(with)), 10);
  EXPECT_EQ(bright_in_corner(render(without)), 0);
}

TEST_F(RenderErrors, MalformedSnapshotsAreRejected) {
  FrameRenderer renderer(*context_, small(), default_render_assets());
  expect_error<std::logic_error>([&] { renderer.draw(); }, {"no snapshot"});
  Snapshot empty;
  expect_error<std::invalid_argument>([&] { renderer.push(empty); }, {"no satellites"});
  Snapshot s = formation_snapshot(20.0);
  s.v.pop_back();
  expect_error<std::invalid_argument>([&] { renderer.push(s); }, {"3 positions but 2 velocities"});
  s = formation_snapshot(20.0);
  s.pairs.clear();
  expect_error<std::invalid_argument>([&] { renderer.push(s); }, {"0 pair diagnostics", "expected 2"});
}

}  // namespace
}  // namespace ff::render::test
