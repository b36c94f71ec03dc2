#pragma once
// Shared pieces of the renderer tests: a synthetic formation (Keplerian orbits, no force
// model), an image difference metric, and golden-image handling.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "render/frame_renderer.hpp"
#include "render/image_file.hpp"
#include "sim/diagnostics/relative_motion.hpp"
#include "sim/kepler.hpp"
#include "sim/snapshot.hpp"
#include "sim/units.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace ff::render::test {

// The satellites at these elements, with their pair diagnostics against satellite 1 (t = 0).
inline Snapshot snapshot_of(std::initializer_list<KeplerElements> elements) {
  Snapshot s;
  for (const KeplerElements& el : elements) {
    const CartesianState c = elements_to_state(el);
    s.r.push_back(c.r);
    s.v.push_back(c.v);
  }
  const SatelliteDiagnostics d1 = satellite_diagnostics(s.r[0], s.v[0]);
  for (std::size_t k = 1; k < s.r.size(); ++k)
    s.pairs.push_back(pair_diagnostics(s.r[0], s.v[0], d1, s.r[k], satellite_diagnostics(s.r[k], s.v[k])));
  return s;
}

// Three satellites near a = 7000 km, i = 50 deg: satellite 2 on a 2:1 relative ellipse around
// satellite 1 (e = 0.003, about 42 x 21 km), satellite 3 on a smaller ellipse 28 km ahead.
// The Sun lights the ground below the formation from the side, so the terminator is in view.
inline Snapshot formation_snapshot(double t_tu, double satellite2_along_offset_rad = 0.0) {
  const double a = units::km_to_re(7000.0);
  const double n = std::pow(a, -1.5);
  const double M = 0.9 + n * t_tu;
  KeplerElements e1{a, 0.0, 50.0 * units::deg, 30.0 * units::deg, 0.0, M};
  KeplerElements e2{a, 0.003, 50.0 * units::deg, 30.0 * units::deg, 0.0, M + satellite2_along_offset_rad};
  KeplerElements e3{a, 0.0015, 50.0 * units::deg, 30.0 * units::deg, 0.5 * units::pi, M + 0.004 - 0.5 * units::pi};
  Snapshot s = snapshot_of({e1, e2, e3});
  s.t_tu = t_tu;
  // The Earth turns so that satellite 1 is over longitude 15 deg E (Africa) at t = 20 tu.
  const Vec3 r1_end = elements_to_state({a, 0.0, 50.0 * units::deg, 30.0 * units::deg, 0.0, 0.9 + n * 20.0}).r;
  s.earth_angle_rad =
      std::atan2(r1_end.y(), r1_end.x()) - 15.0 * units::deg + units::earth_rotation_rad_tu * (t_tu - 20.0);
  // The Sun 50 deg from the zenith of satellite 1 at t = 20 tu, towards its orbit normal.
  const Vec3 up = r1_end.normalized();
  const Vec3 side =
      up.cross(elements_to_state({a, 0.0, 50.0 * units::deg, 30.0 * units::deg, 0.0, 0.9 + n * 20.0}).v).normalized();
  s.sun_direction = (std::cos(50.0 * units::deg) * up + std::sin(50.0 * units::deg) * side).normalized();
  return s;
}

// `count` snapshots ending at t_end, spread over `span_tu` (oldest first).
inline std::vector<Snapshot> formation_history(double t_end, double span_tu, int count) {
  std::vector<Snapshot> out;
  for (int j = 0; j < count; ++j) out.push_back(formation_snapshot(t_end - span_tu * (count - 1 - j) / (count - 1)));
  return out;
}

inline RgbaImage render(FrameRenderer& renderer) {
  renderer.draw();
  RgbaImage image{renderer.width(), renderer.height(), {}};
  renderer.read_rgba(image.rgba);
  return image;
}

inline RgbaImage crop(const RgbaImage& image, const PixelRect& r) {
  RgbaImage out{r.width, r.height, std::vector<std::uint8_t>(static_cast<std::size_t>(r.width) * r.height * 4)};
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width * 4; ++x)
      out.rgba[static_cast<std::size_t>(y) * r.width * 4 + x] =
          image.rgba[(static_cast<std::size_t>(r.y + y) * image.width + r.x) * 4 + x];
  return out;
}

inline void write_png(const std::filesystem::path& path, const RgbaImage& image) {
  std::filesystem::create_directories(path.parent_path());
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error("cannot write " + path.string());
}

// The golden-image metric: the worst root-mean-square difference of R, G and B (0..255 levels)
// over 8 x 8 pixel tiles laid every 4 pixels. A local metric, so a marker moved by a few pixels
// (a tile of ~50 levels) fails as surely as a global colour shift, while the sub-level rounding
// and one-sample edge differences of another llvmpipe build stay far below the threshold.
// Images of different sizes compare as infinitely different.
inline double worst_tile_rms(const RgbaImage& a, const RgbaImage& b) {
  if (a.width != b.width || a.height != b.height) return INFINITY;
  constexpr int tile = 8, stride = 4;
  double worst = 0.0;
  for (int y0 = 0; y0 + tile <= a.height; y0 += stride)
    for (int x0 = 0; x0 + tile <= a.width; x0 += stride) {
      double sum = 0.0;
      for (int y = y0; y < y0 + tile; ++y)
        for (int x = x0; x < x0 + tile; ++x)
          for (int c = 0; c < 3; ++c) {
            const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4 + c;
            const double d = static_cast<double>(a.rgba[i]) - static_cast<double>(b.rgba[i]);
            sum += d * d;
          }
      worst = std::max(worst, std::sqrt(sum / (tile * tile * 3)));
    }
  return worst;
}

// Threshold of worst_tile_rms (levels). Same-machine renders are bit-identical (0); 6 levels
// leaves room for another Mesa's rounding of blended edges and text, and is an order of
// magnitude below what a marker moved by 3 px or a colour shifted by 8 levels produces.
inline constexpr double golden_threshold_levels = 6.0;

inline bool matches_golden(const RgbaImage& candidate, const RgbaImage& golden) {
  return worst_tile_rms(candidate, golden) <= golden_threshold_levels;
}

inline std::filesystem::path golden_dir() {
  return (std::filesystem::path(FORMFLIGHT_ASSET_DIR) / ".." / "tests" / "data" / "golden").lexically_normal();
}

// Where candidates for review go: golden_candidates/ beside the test executable.
inline std::filesystem::path candidate_dir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / "golden_candidates";
}

// Compares with tests/data/golden/NAME.png. A missing baseline fails unless FORMFLIGHT_UPDATE_GOLDEN=1
// (which writes the candidate as the new baseline); a missing or failing baseline writes the
// candidate into candidate_dir() and prints its path.
inline bool golden_update_requested() {
  const char* update = std::getenv("FORMFLIGHT_UPDATE_GOLDEN");
  return update != nullptr && std::string(update) == "1";
}

// candidate_name: the file name for the review copy (default: the baseline's name).
inline void expect_matches_golden(const std::string& name, const RgbaImage& candidate,
                                  const std::string& candidate_name = "") {
  const auto golden_path = golden_dir() / (name + ".png");
  if (golden_update_requested()) {
    write_png(golden_path, candidate);
    std::printf("wrote baseline %s\n", std::filesystem::weakly_canonical(golden_path).c_str());
    return;
  }
  const auto candidate_path = candidate_dir() / ((candidate_name.empty() ? name : candidate_name) + ".png");
  if (!std::filesystem::exists(golden_path)) {
    write_png(candidate_path, candidate);
    ADD_FAILURE() << "no baseline " << golden_path << "; candidate written to " << candidate_path
                  << " (FORMFLIGHT_UPDATE_GOLDEN=1 writes the baseline)";
    return;
  }
  const RgbaImage golden = read_image(golden_path);
  const double rms = worst_tile_rms(candidate, golden);
  std::printf("%s: worst 8x8 tile RMS difference %.3f levels (threshold %.1f)\n", name.c_str(), rms,
              golden_threshold_levels);
  if (rms > golden_threshold_levels) {
    write_png(candidate_path, candidate);
    ADD_FAILURE() << name << " differs from " << golden_path << ": worst tile RMS " << rms << " > "
                  << golden_threshold_levels << "; candidate written to " << candidate_path;
  }
}

}  // namespace ff::render::test
