// Both off-screen backends produce a frame: OSMesa must work here; EGL is skipped (with the
// reason) where no EGL display can be opened.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/gl_context.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 192, height = 108;

RgbaImage render_with(GlContext& context) {
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  FrameRenderer renderer(context, s, default_render_assets());
  for (const Snapshot& snapshot : formation_history(20.0, 7.3, 40)) renderer.push(snapshot);
  return render(renderer);
}

// A real frame: opaque, and more than the background colour (the Earth fills part of the view).
void expect_a_frame(const RgbaImage& image) {
  ASSERT_EQ(image.rgba.size(), static_cast<std::size_t>(width) * height * 4);
  int bright = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    EXPECT_EQ(image.rgba[i + 3], 255);
    if (image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2] > 150) ++bright;
  }
  EXPECT_GT(bright, width * height / 10);
}

std::unique_ptr<GlContext> egl_or_skip_reason(std::string& reason) {
  try {
    return make_gl_context(GlBackend::egl, width, height);
  } catch (const std::runtime_error& e) {
    reason = e.what();
    return nullptr;
  }
}

TEST(RenderBackends, OsmesaProducesAFrame) {
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  EXPECT_EQ(context->backend(), GlBackend::osmesa);
  std::printf("osmesa: %s\n", context->description().c_str());
  expect_a_frame(render_with(*context));
}

TEST(RenderBackends, EglProducesAFrame) {
  std::string reason;
  auto context = egl_or_skip_reason(reason);
  if (!context) GTEST_SKIP() << "EGL is unavailable here: " << reason;
  EXPECT_EQ(context->backend(), GlBackend::egl);
  std::printf("egl: %s\n", context->description().c_str());
  const RgbaImage egl = render_with(*context);
  expect_a_frame(egl);
  // The same rasteriser behind both backends gives the same picture.
  auto osmesa = make_gl_context(GlBackend::osmesa, width, height);
  if (osmesa->description() == context->description()) {
    const RgbaImage reference = render_with(*osmesa);
    std::printf("egl vs osmesa: worst tile RMS %.3f levels\n", worst_tile_rms(egl, reference));
    EXPECT_TRUE(matches_golden(egl, reference));
  }
}

TEST(RenderBackends, AutomaticChoosesAWorkingBackend) {
  auto context = make_gl_context(GlBackend::automatic, width, height);
  EXPECT_NE(context->backend(), GlBackend::automatic);
  std::printf("automatic chose %s\n", std::string(to_string(context->backend())).c_str());
  expect_a_frame(render_with(*context));
}

// Contexts of both backends alive in one thread, used in turn: each renderer makes its own
// context current, so the frames do not depend on the order.
TEST(RenderBackends, ContextsOfBothBackendsCanBeUsedInTurn) {
  std::string reason;
  auto egl = egl_or_skip_reason(reason);
  if (!egl) GTEST_SKIP() << "EGL is unavailable here: " << reason;
  auto osmesa = make_gl_context(GlBackend::osmesa, width, height);
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  FrameRenderer on_osmesa(*osmesa, s, default_render_assets());
  FrameRenderer on_egl(*egl, s, default_render_assets());
  const Snapshot snapshot = formation_snapshot(20.0);
  on_osmesa.push(snapshot);
  on_egl.push(snapshot);
  const RgbaImage first = render(on_osmesa);
  const RgbaImage from_egl = render(on_egl);
  const RgbaImage again = render(on_osmesa);
  expect_a_frame(from_egl);
  EXPECT_EQ(std::memcmp(first.rgba.data(), again.rgba.data(), first.rgba.size()), 0);
}

// Run in a child process (below) whose EGL has no vendor library: the egl backend must say why
// it is unavailable, and automatic must fall back to OSMesa.
TEST(RenderBackends, DISABLED_ChildWithoutEgl) {
  std::string reason;
  if (egl_or_skip_reason(reason)) GTEST_SKIP() << "EGL still works in the child";
  std::printf("egl unavailable: %s\n", reason.c_str());
  EXPECT_EQ(reason.rfind("egl: ", 0), 0u) << reason;
  auto context = make_gl_context(GlBackend::automatic, width, height);
  EXPECT_EQ(context->backend(), GlBackend::osmesa);
  expect_a_frame(render_with(*context));
}

TEST(RenderBackends, WithoutEglAutomaticFallsBackToOsmesa) {
  // glvnd's libEGL finds its vendors (Mesa's libEGL_mesa) through this variable; pointing it at
  // no file leaves EGL without a platform.
  const auto out = std::filesystem::temp_directory_path() / ("formflight_render_child_" + std::to_string(::getpid()));
  const std::string command =
      "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json '" +
      std::filesystem::read_symlink("/proc/self/exe").string() +
      "' --gtest_also_run_disabled_tests --gtest_filter=RenderBackends.DISABLED_ChildWithoutEgl >'" + out.string() +
      "' 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(out);
  if (text.find("EGL still works in the child") != std::string::npos)
    GTEST_SKIP() << "this EGL does not read __EGL_VENDOR_LIBRARY_FILENAMES (not glvnd)";
  EXPECT_EQ(status, 0) << text;
  EXPECT_NE(text.find("[  PASSED  ] 1 test"), std::string::npos) << text;
  const auto line = text.find("egl unavailable: ");
  if (line != std::string::npos) std::printf("%s\n", text.substr(line, text.find('\n', line) - line).c_str());
}

TEST(RenderBackends, BackendNamesParse) {
  EXPECT_EQ(parse_gl_backend("osmesa"), GlBackend::osmesa);
  EXPECT_EQ(parse_gl_backend("egl"), GlBackend::egl);
  EXPECT_EQ(parse_gl_backend("automatic"), GlBackend::automatic);
  EXPECT_EQ(to_string(GlBackend::egl), "egl");
  try {
    parse_gl_backend("vulkan");
    ADD_FAILURE() << "accepted an unknown backend";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'vulkan'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ff::render::test
