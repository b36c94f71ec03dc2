#include "app/interchange/oem_interpolation.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "sim/ephemeris/epoch.hpp"
#include "sim/units.hpp"

namespace ff::oem {

namespace {

double seconds_between(const Epoch& from, const Epoch& to) { return days_between(from, to) * units::seconds_per_day; }

// Index of the first sample of the window of `points` samples around `epoch`.
std::size_t window_start(const Segment& s, const Epoch& epoch, std::size_t points) {
  const auto after = std::upper_bound(s.samples.begin(), s.samples.end(), epoch,
                                      [](const Epoch& e, const Sample& x) { return days_between(e, x.epoch) > 0.0; });
  const std::size_t at = static_cast<std::size_t>(std::max<long>(0, (after - s.samples.begin()) - 1));
  const std::size_t back = (points - 1) / 2;
  const std::size_t first = at >= back ? at - back : 0;
  return std::min(first, s.samples.size() - points);
}

// Hermite interpolation through values and derivatives at the nodes (Newton divided differences
// on doubled nodes); returns the value and the derivative at x.
StateVector hermite(const std::vector<double>& t, const std::vector<Vec3>& f, const std::vector<Vec3>& df, double x) {
  const std::size_t m = t.size();
  const std::size_t n = 2 * m;
  std::vector<double> z(n);
  std::vector<Vec3> q(n);
  for (std::size_t i = 0; i < m; ++i) {
    z[2 * i] = z[2 * i + 1] = t[i];
    q[2 * i] = q[2 * i + 1] = f[i];
  }
  // Column j of the table overwrites q from the bottom; coefficients are q[0..n-1] at the end.
  std::vector<Vec3> coefficient(n);
  coefficient[0] = q[0];
  for (std::size_t j = 1; j < n; ++j) {
    for (std::size_t i = n - 1; i >= j; --i) {
      if (j == 1 && z[i] == z[i - 1]) {
        q[i] = df[i / 2];
      } else {
        q[i] = (q[i] - q[i - 1]) / (z[i] - z[i - j]);
      }
    }
    coefficient[j] = q[j];
  }
  // Horner for the Newton form and its derivative.
  Vec3 p = coefficient[n - 1];
  Vec3 dp = Vec3::Zero();
  for (std::size_t k = n - 1; k-- > 0;) {
    dp = dp * (x - z[k]) + p;
    p = p * (x - z[k]) + coefficient[k];
  }
  return StateVector{p, dp};
}

Vec3 lagrange(const std::vector<double>& t, const std::vector<Vec3>& f, double x) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    double w = 1.0;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (j != i) w *= (x - t[j]) / (t[i] - t[j]);
    sum += w * f[i];
  }
  return sum;
}

StateVector interpolate_with(const Segment& s, const Epoch& epoch, Interpolation method, int degree) {
  const std::size_t wanted = method == Interpolation::hermite  ? static_cast<std::size_t>(std::max(2, (degree + 1) / 2))
                             : method == Interpolation::linear ? 2
                                                               : static_cast<std::size_t>(degree + 1);
  const std::size_t points = std::min(wanted, s.samples.size());
  const std::size_t first = window_start(s, epoch, points);
  const Epoch& centre = s.samples[first + points / 2].epoch;
  std::vector<double> t(points);
  std::vector<Vec3> r(points), v(points);
  for (std::size_t k = 0; k < points; ++k) {
    const Sample& x = s.samples[first + k];
    t[k] = seconds_between(centre, x.epoch);
    r[k] = x.r_km;
    v[k] = x.v_kmps;
  }
  const double at = seconds_between(centre, epoch);
  if (points == 1) return StateVector{r[0], v[0]};
  if (method == Interpolation::hermite) return hermite(t, r, v, at);
  return StateVector{lagrange(t, r, at), lagrange(t, v, at)};
}

}  // namespace

bool covers(const Segment& s, const Epoch& epoch) {
  return !s.samples.empty() && days_between(s.samples.front().epoch, epoch) >= 0.0 &&
         days_between(epoch, s.samples.back().epoch) >= 0.0;
}

StateVector interpolate(const Segment& s, const Epoch& epoch) {
  if (!covers(s, epoch)) throw std::out_of_range("the epoch is outside the segment's samples");
  if (!s.interpolation) return interpolate_with(s, epoch, Interpolation::hermite, kDefaultHermiteDegree);
  return interpolate_with(s, epoch, *s.interpolation, s.interpolation_degree);
}

double hermite_error_estimate_km(const Segment& s, int degree, int checks) {
  if (s.samples.size() < 2) return 0.0;
  const std::size_t intervals = s.samples.size() - 1;
  const std::size_t stride = std::max<std::size_t>(1, intervals / static_cast<std::size_t>(std::max(1, checks)));
  double worst = 0.0;
  for (std::size_t k = 0; k < intervals; k += stride) {
    const Epoch& a = s.samples[k].epoch;
    const Epoch middle = epoch_plus_tu(a, 0.5 * days_between(a, s.samples[k + 1].epoch) * units::day_tu);
    const Vec3 low = interpolate_with(s, middle, Interpolation::hermite, degree).r;
    const Vec3 high = interpolate_with(s, middle, Interpolation::hermite, degree + 4).r;
    worst = std::max(worst, (low - high).norm());
  }
  return worst;
}

}  // namespace ff::oem
