#include "app/interchange/czml_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "app/interchange/czml_numbers.hpp"
#include "app/interchange/trajectory_oem.hpp"
#include "render/palette.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/ephemeris/time_scale.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

constexpr double kMetresPerRe = units::earth_radius_km * 1000.0;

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

// The kept samples of an interval: from `first` every `stride`-th run sample, and `last` (which
// need not fall on the stride), held as that rule rather than as a list: a list of every sample
// of a 2.6-year run is 1.6 MB, and the stride search builds one per trial.
struct KeptSamples {
  std::size_t first = 0, last = 0, stride = 1;
  std::size_t size() const { return (last - first) / stride + 1 + ((last - first) % stride != 0 ? 1 : 0); }
  std::size_t operator[](std::size_t m) const { return std::min(first + m * stride, last); }
  // Cesium's window of `points` kept samples for a time after kept sample j: from
  // j - floor((points - 1) / 2), pushed inward at the ends. Returns its first kept sample.
  std::size_t window_start(std::size_t j, std::size_t points) const {
    const std::size_t back = (points - 1) / 2;
    return std::min(j >= back ? j - back : 0, size() - points);
  }
  // Whether the window from kept sample `from` spans (points - 1) steps of `step` run samples (its
  // weights then depend only on the offset from its first sample).
  bool even_window(std::size_t from, std::size_t points, std::size_t step) const {
    return (*this)[from + points - 1] - (*this)[from] == step * (points - 1);
  }
};

// One interval of a satellite's position: its run samples [first, last] (the interval's times)
// and the samples kept to interpolate it, which reach past the interval so that Cesium's window
// is centred everywhere inside it.
struct PositionInterval {
  std::size_t first = 0, last = 0;
  KeptSamples kept;
};

// A satellite's position as Cesium will see it: LAGRANGE through positions or HERMITE through
// positions and velocities, a degree, and three intervals (the middle one downsampled, the two ends
// with every run sample, where a sparse window could not be centred), or one interval with every
// sample for short runs.
struct Downsampled {
  bool hermite = false;
  int degree = 5;  // Lagrange: points - 1; Hermite: 2 points - 1 (a value and a slope per point)
  int points() const { return hermite ? (degree + 1) / 2 : degree + 1; }
  // The bytes a kept sample costs in the file, about: 4 numbers, or 7 with the velocity.
  std::size_t cost() const { return kept() * (hermite ? 7 : 4); }
  std::vector<PositionInterval> intervals;
  double worst_km = 0.0;
  std::size_t kept() const {
    std::size_t n = 0;
    for (const auto& interval : intervals) n += interval.kept.size();
    return n;
  }
};

// Every stride-th sample from 0, and the last.
KeptSamples strided(std::size_t samples, std::size_t stride) { return KeptSamples{0, samples - 1, stride}; }

KeptSamples every(std::size_t first, std::size_t last) { return KeptSamples{first, last, 1}; }

// The largest distance (km) between the Lagrange interpolant of degree d through the kept
// samples (Cesium's window: for a time after kept sample j, the d + 1 kept samples from
// j - floor(d / 2), pushed inward at the ends) and the run's position, over the run samples
// lo..hi; it stops early once above `limit_km`. In an evenly strided window the weights of a
// sample depend only on its offset from the window's first sample: they are computed once per
// offset.
double lagrange_error_km(const Trajectory& tr, std::size_t k, const KeptSamples& kept, int degree, std::size_t lo,
                         std::size_t hi, double limit_km) {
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
  std::vector<double> direct;
  double worst = 0.0;
  std::size_t j = 0;  // kept[j] <= i < kept[j + 1]
  for (std::size_t i = lo; i <= hi; ++i) {
    while (j + 1 < kept.size() && kept[j + 1] <= i) ++j;
    if (kept[j] == i) continue;  // Cesium returns a sample as it is
    const std::size_t first = kept.window_start(j, points);
    const std::vector<double>* w = &direct;
    if (kept.even_window(first, points, stride)) {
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

// As lagrange_error_km, for Cesium's HERMITE interpolation through the positions and velocities of
// `points` kept samples (HermitePolynomialApproximation with one derivative: its window of
// max(floor((degree + 1) / 2), 2) samples, chosen as for LAGRANGE). The interpolant is
// sum_a h_a(t) r_a + g_a(t) v_a with l_a the Lagrange basis of the window's times,
// h_a = (1 - 2 l_a'(t_a) (t - t_a)) l_a^2 and g_a = (t - t_a) l_a^2; the weights of an evenly strided
// window depend only on the offset from its first sample and are computed once per offset.
double hermite_error_km(const Trajectory& tr, std::size_t k, const KeptSamples& kept, std::size_t points,
                        std::size_t lo, std::size_t hi, double limit_km) {
  points = std::min(points, kept.size());
  const std::size_t stride = kept.size() > 1 ? kept[1] - kept[0] : 1;
  struct Weights {
    std::vector<double> h, g;
  };
  std::vector<Weights> cached(stride * points);
  const auto weights_of = [&](std::size_t first, std::size_t i, Weights& w) {
    const double t = tr.t_tu[i];
    w.h.assign(points, 0.0);
    w.g.assign(points, 0.0);
    for (std::size_t a = 0; a < points; ++a) {
      const double ta = tr.t_tu[kept[first + a]];
      double l = 1.0, slope = 0.0;
      for (std::size_t b = 0; b < points; ++b) {
        if (b == a) continue;
        const double tb = tr.t_tu[kept[first + b]];
        l *= (t - tb) / (ta - tb);
        slope += 1.0 / (ta - tb);
      }
      w.h[a] = (1.0 - 2.0 * slope * (t - ta)) * l * l;
      w.g[a] = (t - ta) * l * l;
    }
  };
  Weights direct;
  double worst = 0.0;
  std::size_t j = 0;  // kept[j] <= i < kept[j + 1]
  for (std::size_t i = lo; i <= hi; ++i) {
    while (j + 1 < kept.size() && kept[j + 1] <= i) ++j;
    if (kept[j] == i) continue;  // Cesium returns a sample as it is
    const std::size_t first = kept.window_start(j, points);
    const Weights* w = &direct;
    if (kept.even_window(first, points, stride)) {
      Weights& slot = cached[i - kept[first]];
      if (slot.h.empty()) weights_of(first, i, slot);
      w = &slot;
    } else {
      weights_of(first, i, direct);
    }
    Vec3 sum = Vec3::Zero();
    for (std::size_t a = 0; a < points; ++a)
      sum += w->h[a] * tr.position(kept[first + a], k) + w->g[a] * tr.velocity(kept[first + a], k);
    worst = std::max(worst, units::re_to_km((sum - tr.position(i, k)).norm()));
    if (worst > limit_km) return worst;
  }
  return worst;
}

// The three intervals for a stride, algorithm and degree (one with every sample when the run is too
// short).
Downsampled intervals_for(std::size_t samples, std::size_t stride, bool hermite, int degree) {
  Downsampled d;
  d.hermite = hermite;
  d.degree = degree;
  const std::size_t span = static_cast<std::size_t>(d.points() - 1);  // a window's reach in kept samples
  const std::size_t edge = stride * span;
  const std::size_t reach = span;
  if (stride == 1 || samples <= 4 * edge + 2 * reach) {
    d.intervals.push_back(PositionInterval{0, samples - 1, every(0, samples - 1)});
    return d;
  }
  const std::size_t a = edge;
  const std::size_t b = samples - 1 - edge;
  d.intervals.push_back(PositionInterval{0, a, every(0, a + reach)});
  d.intervals.push_back(PositionInterval{a, b, strided(samples, stride)});
  d.intervals.push_back(PositionInterval{b, samples - 1, every(b - reach, samples - 1)});
  return d;
}

double error_km(const Trajectory& tr, std::size_t k, const Downsampled& d, double limit_km) {
  double worst = 0.0;
  for (const PositionInterval& interval : d.intervals) {
    worst = std::max(
        worst, d.hermite ? hermite_error_km(tr, k, interval.kept, static_cast<std::size_t>(d.points()), interval.first,
                                            interval.last, limit_km)
                         : lagrange_error_km(tr, k, interval.kept, d.degree, interval.first, interval.last, limit_km));
    if (worst > limit_km) break;
  }
  return worst;
}

// The smallest file within the bound: for each algorithm and degree the largest stride that fits
// (doubling, then bisection between the last stride that fitted and the first that did not).
Downsampled downsample(const Trajectory& tr, std::size_t k, double error_bound_km) {
  // Leave room in the bound for the rounding of the written numbers: positions to 1 m (0.9 m at
  // most), velocities to 0.1 mm/s (under 1 m over a window), times to 1 ms (under 4 m of orbital
  // motion).
  const double budget_km = error_bound_km - 0.005;
  Downsampled best = intervals_for(tr.samples(), 1, false, 5);
  const std::pair<bool, int> methods[] = {{false, 5}, {false, 7}, {false, 9}, {false, 11}, {false, 13}, {false, 15},
                                          {true, 5},  {true, 7},  {true, 9},  {true, 11},  {true, 13},  {true, 15}};
  for (const auto& [hermite, degree] : methods) {
    const auto fits = [&, hermite = hermite, degree = degree](std::size_t stride, Downsampled& out) {
      out = intervals_for(tr.samples(), stride, hermite, degree);
      out.worst_km = error_km(tr, k, out, budget_km);
      return out.worst_km <= budget_km;
    };
    std::size_t good = 1;
    Downsampled good_d = intervals_for(tr.samples(), 1, hermite, degree);
    Downsampled trial;
    std::size_t bad = 0;
    for (std::size_t stride = 2; stride < tr.samples(); stride *= 2) {
      if (!fits(stride, trial)) {
        bad = stride;
        break;
      }
      good = stride;
      good_d = trial;
    }
    if (bad == 0) bad = std::max<std::size_t>(good + 1, tr.samples());
    // The bisection looks for the largest stride below `bad` that fits; when no stride there could
    // give a smaller file than the best so far, the answer cannot change and the search is skipped.
    std::size_t least_cost = good_d.cost();
    for (std::size_t stride = good + 1; stride < bad; ++stride)
      least_cost = std::min(least_cost, intervals_for(tr.samples(), stride, hermite, degree).cost());
    if (least_cost >= best.cost()) continue;
    while (bad - good > 1) {
      const std::size_t middle = good + (bad - good) / 2;
      if (fits(middle, trial)) {
        good = middle;
        good_d = trial;
      } else {
        bad = middle;
      }
    }
    if (good_d.cost() < best.cost()) best = good_d;
  }
  return best;
}

void append_rgba(std::string& out, const render::Rgb8& c, int alpha) {
  out += "{\"rgba\":[" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," +
         std::to_string(alpha) + "]}";
}

// Satellite k's packet: its label, point, path and downsampled position.
std::string satellite_packet(const Trajectory& tr, std::size_t k, const Downsampled& d, const std::string& interval,
                             const Epoch& start, double orbit_s) {
  std::string out;
  out.reserve(1024 + 12 * d.cost());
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
  czml::append_shortest(out, orbit_s);
  out += ",\"trailTime\":";
  czml::append_shortest(out, orbit_s);
  out += ",\"material\":{\"solidColor\":{\"color\":";
  append_rgba(out, colour, 255);
  out += "}}},\"position\":[";
  for (std::size_t n = 0; n < d.intervals.size(); ++n) {
    const PositionInterval& interval = d.intervals[n];
    if (n > 0) out += ',';
    const Epoch from = epoch_plus_tu(tr.epoch, tr.t_tu[interval.first]);
    const Epoch to = epoch_plus_tu(tr.epoch, tr.t_tu[interval.last]);
    out += "{\"interval\":\"" + utc_text(from) + "/" + utc_text(to) +
           "\",\"referenceFrame\":\"INERTIAL\",\"interpolationAlgorithm\":\"" + (d.hermite ? "HERMITE" : "LAGRANGE") +
           "\",\"interpolationDegree\":" + std::to_string(d.degree) + ",\"epoch\":\"" + utc_text(start) +
           (d.hermite ? "\",\"cartesianVelocity\":[" : "\",\"cartesian\":[");
    for (std::size_t m = 0; m < interval.kept.size(); ++m) {
      const std::size_t i = interval.kept[m];
      if (m > 0) out += ',';
      czml::append_shortest(out, rounded((tr.t_tu[i] - tr.t_tu.front()) * units::time_unit_s, 1e-3));
      for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        czml::append_metres(out, rounded(tr.position(i, k)[axis] * kMetresPerRe, 1.0));
      }
      if (d.hermite) {
        for (int axis = 0; axis < 3; ++axis) {
          out += ',';
          czml::append_fixed4(out, tr.velocity(i, k)[axis] * kMetresPerRe / units::time_unit_s);
        }
      }
    }
    out += "]}";
  }
  out += "]}";
  return out;
}

// The satellites' downsampling and packets, each satellite on its own thread up to the machine's
// cores: they are independent and read the trajectory only, so the bytes do not depend on the
// thread count.
void make_packets(const Trajectory& tr, double error_bound_km, const std::string& interval, const Epoch& start,
                  double orbit_s, std::vector<Downsampled>& plans, std::vector<std::string>& packets) {
  plans.resize(tr.satellites);
  packets.resize(tr.satellites);
  const std::size_t threads = std::min<std::size_t>(tr.satellites, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::exception_ptr> failures(threads);
  const auto work = [&](std::size_t from) {
    try {
      for (std::size_t k = from; k < tr.satellites; k += threads) {
        plans[k] = downsample(tr, k, error_bound_km);
        packets[k] = satellite_packet(tr, k, plans[k], interval, start, orbit_s);
      }
    } catch (...) {
      failures[from] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work, t);
  work(0);
  for (std::thread& helper : helpers) helper.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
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

  std::vector<Downsampled> plans;
  std::vector<std::string> packets;
  make_packets(tr, options.error_km, interval, start, orbit_s, plans, packets);
  std::size_t bytes = 0;
  for (const std::string& packet : packets) bytes += packet.size();
  CzmlReport totals;
  std::string out;
  out.reserve(4096 + 512 * tr.satellites + bytes);
  out += "[\n{\"id\":\"document\",\"name\":";
  append_json_string(out, options.title);
  out += ",\"version\":\"1.0\",\"description\":";
  append_json_string(out, "formflight trajectory; positions within " + std::to_string(options.error_km) +
                              " km of the run's at every run sample");
  out += ",\"clock\":{\"interval\":\"" + interval + "\",\"currentTime\":\"" + utc_text(start) +
         "\",\"multiplier\":600,\"range\":\"LOOP_STOP\",\"step\":\"SYSTEM_CLOCK_MULTIPLIER\"}}";
  for (std::size_t k = 0; k < tr.satellites; ++k) {
    totals.samples_kept += plans[k].kept();
    totals.worst_error_km = std::max(totals.worst_error_km, plans[k].worst_km);
    out += packets[k];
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
