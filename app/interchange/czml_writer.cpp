#include "app/interchange/czml_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "app/interchange/trajectory_oem.hpp"
#include "render/palette.hpp"
#include "sim/epoch.hpp"
#include "sim/time_scale.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

constexpr double kMetresPerRe = units::earth_radius_km * 1000.0;

void append_number(std::string& out, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

// Rounded to the written resolution: 1 m for positions, 1 ms for times.
double rounded(double x, double resolution) { return std::round(x / resolution) * resolution; }

void append_json_string(std::string& out, const std::string& text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else {
      out += c;
    }
  }
  out += '"';
}

std::string utc_text(const Epoch& tt) { return format_epoch_in(TimeScale::utc, tt, 6) + "Z"; }

// The kept samples of one satellite and the error of Cesium's interpolant at every run sample.
struct Downsampled {
  std::vector<std::size_t> kept;
  int degree = 5;
  double worst_km = 0.0;
};

std::vector<std::size_t> strided(std::size_t samples, std::size_t stride) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < samples; i += stride) kept.push_back(i);
  if (kept.back() != samples - 1) kept.push_back(samples - 1);
  return kept;
}

// The largest distance (km) between the Lagrange interpolant of degree d through the kept
// samples (Cesium's window: for a time after kept sample j, the d + 1 kept samples from
// j - floor(d / 2), pushed inward at the ends) and the run's position, over all run samples;
// it stops early once above `limit_km`. The kept samples are evenly strided but for the last, so
// the weights of a sample depend only on its offset from its window's first sample: they are
// computed once per offset for the regular windows.
double lagrange_error_km(const Trajectory& tr, std::size_t k, const std::vector<std::size_t>& kept, int degree,
                         double limit_km) {
  const std::size_t points = std::min<std::size_t>(static_cast<std::size_t>(degree) + 1, kept.size());
  const std::size_t stride = kept.size() > 1 ? kept[1] - kept[0] : 1;
  std::vector<std::vector<double>> cached(stride * points);
  const auto weights_of = [&](std::size_t first, std::size_t i, std::vector<double>& w) {
    const double t = tr.t_tu[i];
    w.assign(points, 1.0);
    for (std::size_t a = 0; a < points; ++a) {
      const double ta = tr.t_tu[kept[first + a]];
      for (std::size_t b = 0; b < points; ++b)
        if (b != a) w[a] *= (t - tr.t_tu[kept[first + b]]) / (ta - tr.t_tu[kept[first + b]]);
    }
  };
  const bool last_regular = kept.size() < 2 || kept.back() - kept[kept.size() - 2] == stride;
  std::vector<double> direct;
  double worst = 0.0;
  std::size_t j = 0;  // kept[j] <= i < kept[j + 1]
  for (std::size_t i = 0; i < tr.samples(); ++i) {
    while (j + 1 < kept.size() && kept[j + 1] <= i) ++j;
    if (kept[j] == i) continue;  // Cesium returns a sample as it is
    const std::size_t back = (points - 1) / 2;
    std::size_t first = j >= back ? j - back : 0;
    first = std::min(first, kept.size() - points);
    const std::vector<double>* w = &direct;
    if (last_regular || first + points < kept.size()) {
      std::vector<double>& slot = cached[i - kept[first]];
      if (slot.empty()) weights_of(first, i, slot);
      w = &slot;
    } else {
      weights_of(first, i, direct);
    }
    Vec3 sum = Vec3::Zero();
    for (std::size_t a = 0; a < points; ++a) sum += (*w)[a] * tr.position(kept[first + a], k);
    worst = std::max(worst, units::re_to_km((sum - tr.position(i, k)).norm()));
    if (worst > limit_km) return worst;
  }
  return worst;
}

Downsampled downsample(const Trajectory& tr, std::size_t k, double error_km) {
  // Leave room in the bound for the rounding of the written numbers: positions to 1 m (0.9 m at
  // most), times to 1 ms (under 4 m of orbital motion).
  const double budget_km = error_km - 0.005;
  Downsampled best;
  best.kept = strided(tr.samples(), 1);
  best.worst_km = 0.0;
  for (const int degree : {5, 7, 9, 11, 13, 15}) {
    const auto fits = [&](std::size_t stride, double& worst) {
      worst = lagrange_error_km(tr, k, strided(tr.samples(), stride), degree, budget_km);
      return worst <= budget_km;
    };
    // Doubling, then bisection between the last stride that fitted and the first that did not.
    std::size_t good = 1;
    double good_worst = 0.0;
    double worst = 0.0;
    std::size_t bad = 0;
    for (std::size_t stride = 2; stride < tr.samples(); stride *= 2) {
      if (!fits(stride, worst)) {
        bad = stride;
        break;
      }
      good = stride;
      good_worst = worst;
    }
    if (bad == 0) bad = std::max<std::size_t>(good + 1, tr.samples());
    while (bad - good > 1) {
      const std::size_t middle = good + (bad - good) / 2;
      if (fits(middle, worst)) {
        good = middle;
        good_worst = worst;
      } else {
        bad = middle;
      }
    }
    std::vector<std::size_t> kept = strided(tr.samples(), good);
    if (kept.size() < best.kept.size()) best = Downsampled{std::move(kept), degree, good_worst};
  }
  return best;
}

void append_rgba(std::string& out, const render::Rgb8& c, int alpha) {
  out += "{\"rgba\":[" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," +
         std::to_string(alpha) + "]}";
}

}  // namespace

std::string write_czml(const Trajectory& tr, const CzmlOptions& options, CzmlReport* report) {
  if (tr.samples() == 0 || tr.satellites == 0) throw std::invalid_argument("the run kept no trajectory samples");
  if (!(options.error_km >= 0.01)) throw std::invalid_argument("the CZML error bound must be at least 0.01 km");
  const Epoch start = epoch_plus_tu(tr.epoch, tr.t_tu.front());
  const Epoch stop = epoch_plus_tu(tr.epoch, tr.t_tu.back());
  const std::string interval = utc_text(start) + "/" + utc_text(stop);
  // One orbit of satellite 1 from its first state (vis-viva, mu = 1).
  const Vec3& r0 = tr.position(0, 0);
  const double inverse_a = 2.0 / r0.norm() - tr.velocity(0, 0).squaredNorm();
  const double orbit_s =
      inverse_a > 0.0 ? units::two_pi * std::pow(1.0 / inverse_a, 1.5) * units::time_unit_s : 86400.0;

  CzmlReport totals;
  std::string out = "[\n{\"id\":\"document\",\"name\":";
  append_json_string(out, options.title);
  out += ",\"version\":\"1.0\",\"description\":";
  append_json_string(out, "formflight trajectory; positions within " + std::to_string(options.error_km) +
                              " km of the run's at every run sample");
  out += ",\"clock\":{\"interval\":\"" + interval + "\",\"currentTime\":\"" + utc_text(start) +
         "\",\"multiplier\":600,\"range\":\"LOOP_STOP\",\"step\":\"SYSTEM_CLOCK_MULTIPLIER\"}}";
  for (std::size_t k = 0; k < tr.satellites; ++k) {
    const Downsampled d = downsample(tr, k, options.error_km);
    totals.samples_kept += d.kept.size();
    totals.worst_error_km = std::max(totals.worst_error_km, d.worst_km);
    const std::string name = satellite_object_name(k);
    const render::Rgb8 colour = render::satellite_colour(k);
    out += ",\n{\"id\":\"" + name + "\",\"name\":\"" + name + "\",\"availability\":\"" + interval + "\",";
    out += "\"label\":{\"text\":\"" + name +
           "\",\"font\":\"12pt sans-serif\",\"horizontalOrigin\":\"LEFT\","
           "\"pixelOffset\":{\"cartesian2\":[8,0]},\"fillColor\":";
    append_rgba(out, colour, 255);
    out += "},\"point\":{\"pixelSize\":6,\"color\":";
    append_rgba(out, colour, 255);
    out += "},\"path\":{\"width\":1,\"resolution\":60,\"leadTime\":";
    append_number(out, orbit_s);
    out += ",\"trailTime\":";
    append_number(out, orbit_s);
    out += ",\"material\":{\"solidColor\":{\"color\":";
    append_rgba(out, colour, 255);
    out +=
        "}}},\"position\":{\"referenceFrame\":\"INERTIAL\",\"interpolationAlgorithm\":\"LAGRANGE\","
        "\"interpolationDegree\":" +
        std::to_string(d.degree) + ",\"epoch\":\"" + utc_text(start) + "\",\"cartesian\":[";
    for (std::size_t n = 0; n < d.kept.size(); ++n) {
      const std::size_t i = d.kept[n];
      if (n > 0) out += ',';
      append_number(out, rounded((tr.t_tu[i] - tr.t_tu.front()) * units::time_unit_s, 1e-3));
      for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        append_number(out, rounded(tr.position(i, k)[axis] * kMetresPerRe, 1.0));
      }
    }
    out += "]}}";
  }
  for (std::size_t k = 1; k < tr.satellites; ++k) {
    const std::string a = satellite_object_name(0);
    const std::string b = satellite_object_name(k);
    out += ",\n{\"id\":\"" + a + "-" + b + "\",\"availability\":\"" + interval +
           "\",\"polyline\":{\"width\":1,\"arcType\":\"NONE\",\"material\":{\"solidColor\":{\"color\":";
    append_rgba(out, render::Rgb8{255, 255, 255}, 160);
    out += "}},\"positions\":{\"references\":[\"" + a + "#position\",\"" + b + "#position\"]}}}";
  }
  out += "\n]\n";
  if (report) *report = totals;
  return out;
}

}  // namespace ff
