// The peer of `formflight bench propagate`: the paper's full two-satellite run written the way a
// user would write it in plain C++ with off-the-shelf libraries, in SI units:
//   - Boost.odeint: Bulirsch-Stoer with dense output (bulirsch_stoer_dense_out) or controlled
//     Runge-Kutta-Fehlberg 7(8) (make_controlled + runge_kutta_fehlberg78), integrate_times at the
//     sample times;
//   - the Earth's field from GeographicLib's SphericalHarmonic built from the EGM96 36x36
//     coefficients of an ICGEM .gfc file (degree >= 2, FULL normalization, the file's GM and
//     radius), rotating uniformly at n_E from the IAU 2000 Earth rotation angle at the epoch
//     (ERFA eraEra00, UT1 = TT - 69.184 s), plus the central term GM_E / r^2 (GM_E = 398600.5 km^3/s^2,
//     the paper's constant set);
//   - the Sun and the Moon from ERFA (eraEpv00, eraMoon98) through a cache of one-day Chebyshev
//     pieces (12 nodes each), the tidal acceleration GM_b ((r_b - r)/|r_b - r|^3 - r_b/|r_b|^3);
//   - two constant repulsive thrusters of 1e-6 g (g = GM_E / R_E^2) along the line between them.
//
// Usage: odeint_peer --gfc FILE --state FILE --span-s S --sample-s S --method bs|rkf78
//                    --tolerance T --out FILE
// The state file holds "jd1 jd2" (the TT epoch, two-part Julian date) and then one line
// "x y z vx vy vz" per satellite (m, m/s, GCRS axes). The output is binary: per sample time
// (0, sample, 2 sample, ..., span) the 12 doubles of both states. The last line on stdout is
// "evaluations E cpu_s C wall_s W". Tolerance T is odeint's absolute and relative error bound.
#include <erfa.h>

#include <GeographicLib/SphericalHarmonic.hpp>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using State = std::array<double, 12>;
using Vec = std::array<double, 3>;

constexpr double kGmEarth = 398600.5e9;      // m^3/s^2 (the paper's units: R_E = 6378.137 km, tu = 806.811 s)
constexpr double kEarthRadius = 6378137.0;   // m
constexpr double kEarthRate = 7.292115e-5;   // rad/s
constexpr double kGmSun = 1.32712440018e20;  // m^3/s^2
constexpr double kGmMoon = 4.902800066e12;   // m^3/s^2
constexpr double kAu = 149597870700.0;       // m
constexpr double kThrust = 1e-6 * kGmEarth / (kEarthRadius * kEarthRadius);  // m/s^2

struct Field {
  std::vector<double> c, s;
  int degree = 0;
  double gm = 0.0, radius = 0.0;
};

Field read_gfc(const std::string& path, int degree) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::map<std::pair<int, int>, std::pair<double, double>> table;
  Field field;
  field.degree = degree;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "earth_gravity_constant") words >> field.gm;
    if (key == "radius") words >> field.radius;
    if (key == "gfc") {
      int n, m;
      double c, s;
      words >> n >> m >> c >> s;
      table[{n, m}] = {c, s};
    }
  }
  for (int m = 0; m <= degree; ++m)  // GeographicLib's column-major order
    for (int n = m; n <= degree; ++n) {
      const auto cs = n >= 2 ? table.at({n, m}) : std::pair<double, double>{0.0, 0.0};
      field.c.push_back(cs.first);
      if (m > 0) field.s.push_back(cs.second);
    }
  return field;
}

// One body's geocentric position (m) in one-day Chebyshev pieces fitted to ERFA at 12 nodes.
class ChebyshevCache {
 public:
  ChebyshevCache(bool sun, double jd1, double jd2) : sun_(sun), jd1_(jd1), jd2_(jd2) {}
  Vec operator()(double t_s) {
    const double t_day = t_s / 86400.0;
    const long piece = static_cast<long>(std::floor(t_day));
    auto it = pieces_.find(piece);
    if (it == pieces_.end()) it = pieces_.emplace(piece, fit(piece)).first;
    const double x = 2.0 * (t_day - static_cast<double>(piece)) - 1.0;
    Vec r{};
    for (int axis = 0; axis < 3; ++axis) {  // Clenshaw
      double b1 = 0.0, b2 = 0.0;
      for (int m = kNodes - 1; m >= 1; --m) {
        const double b = 2.0 * x * b1 - b2 + it->second[axis][m];
        b2 = b1;
        b1 = b;
      }
      r[axis] = x * b1 - b2 + 0.5 * it->second[axis][0];
    }
    return r;
  }

 private:
  static constexpr int kNodes = 12;
  using Coefficients = std::array<std::array<double, kNodes>, 3>;
  Vec erfa(double t_day) const {
    double pv[2][3];
    if (sun_) {
      double pvb[2][3];
      eraEpv00(jd1_, jd2_ + t_day, pv, pvb);
      return {-pv[0][0] * kAu, -pv[0][1] * kAu, -pv[0][2] * kAu};
    }
    eraMoon98(jd1_, jd2_ + t_day, pv);
    return {pv[0][0] * kAu, pv[0][1] * kAu, pv[0][2] * kAu};
  }
  Coefficients fit(long piece) const {
    Coefficients c{};
    for (int i = 0; i < kNodes; ++i) {
      const double angle = M_PI * (i + 0.5) / kNodes;
      const Vec value = erfa(static_cast<double>(piece) + 0.5 * (std::cos(angle) + 1.0));
      for (int m = 0; m < kNodes; ++m)
        for (int axis = 0; axis < 3; ++axis) c[axis][m] += 2.0 / kNodes * value[axis] * std::cos(m * angle);
    }
    return c;
  }
  bool sun_;
  double jd1_, jd2_;
  std::map<long, Coefficients> pieces_;
};

struct Formation {
  GeographicLib::SphericalHarmonic harmonic;
  double field_scale;  // GM_field / a_field
  double eta0;
  ChebyshevCache sun, moon;
  long evaluations = 0;

  void operator()(const State& x, State& dxdt, double t) {
    ++evaluations;
    const double eta = eta0 + kEarthRate * t;
    const double ce = std::cos(eta), se = std::sin(eta);
    const Vec r_sun = sun(t), r_moon = moon(t);
    for (int k = 0; k < 2; ++k) {
      const double* r = &x[6 * k];
      double* a = &dxdt[6 * k + 3];
      dxdt[6 * k] = x[6 * k + 3];
      dxdt[6 * k + 1] = x[6 * k + 4];
      dxdt[6 * k + 2] = x[6 * k + 5];
      const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      const double central = -kGmEarth / (r2 * std::sqrt(r2));
      double gx, gy, gz;
      harmonic(ce * r[0] + se * r[1], -se * r[0] + ce * r[1], r[2], gx, gy, gz);
      a[0] = central * r[0] + field_scale * (ce * gx - se * gy);
      a[1] = central * r[1] + field_scale * (se * gx + ce * gy);
      a[2] = central * r[2] + field_scale * gz;
      for (const auto& [rb, gm] : {std::pair{r_sun, kGmSun}, std::pair{r_moon, kGmMoon}}) {
        const double d[3] = {rb[0] - r[0], rb[1] - r[1], rb[2] - r[2]};
        const double d3 = std::pow(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.5);
        const double b3 = std::pow(rb[0] * rb[0] + rb[1] * rb[1] + rb[2] * rb[2], 1.5);
        for (int i = 0; i < 3; ++i) a[i] += gm * (d[i] / d3 - rb[i] / b3);
      }
      const double* other = &x[6 * (1 - k)];
      const double away[3] = {r[0] - other[0], r[1] - other[1], r[2] - other[2]};
      const double distance = std::sqrt(away[0] * away[0] + away[1] * away[1] + away[2] * away[2]);
      for (int i = 0; i < 3; ++i) a[i] += kThrust * away[i] / distance;
    }
  }
};

std::string option(int argc, char** argv, const std::string& name) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  throw std::runtime_error("missing " + name);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Field field = read_gfc(option(argc, argv, "--gfc"), 36);
    std::ifstream state_file(option(argc, argv, "--state"));
    double jd1, jd2;
    State x{};
    state_file >> jd1 >> jd2;
    for (double& value : x) state_file >> value;
    if (!state_file) throw std::runtime_error("bad state file");
    const double span = std::stod(option(argc, argv, "--span-s")), sample = std::stod(option(argc, argv, "--sample-s"));
    const std::string method = option(argc, argv, "--method");
    const double tolerance = std::stod(option(argc, argv, "--tolerance"));
    std::FILE* out = std::fopen(option(argc, argv, "--out").c_str(), "wb");
    if (!out) throw std::runtime_error("cannot write the output");

    const double eta0 = eraEra00(jd1, jd2 - 69.184 / 86400.0);
    Formation formation{GeographicLib::SphericalHarmonic(field.c, field.s, field.degree, field.radius,
                                                         GeographicLib::SphericalHarmonic::FULL),
                        field.gm / field.radius, eta0, ChebyshevCache(true, jd1, jd2), ChebyshevCache(false, jd1, jd2)};
    std::vector<double> times;
    for (long k = 0; static_cast<double>(k) * sample < span; ++k) times.push_back(static_cast<double>(k) * sample);
    times.push_back(span);
    const auto observe = [&](const State& s, double) { std::fwrite(s.data(), sizeof(double), s.size(), out); };
    auto system = [&](const State& s, State& d, double t) { formation(s, d, t); };

    const std::clock_t cpu_start = std::clock();
    const auto wall_start = std::chrono::steady_clock::now();
    namespace odeint = boost::numeric::odeint;
    if (method == "bs") {
      odeint::bulirsch_stoer_dense_out<State> stepper(tolerance, tolerance);
      odeint::integrate_times(stepper, system, x, times.begin(), times.end(), 10.0, observe);
    } else if (method == "rkf78") {
      using Stepper = odeint::runge_kutta_fehlberg78<State>;
      using Checker = odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>;
      odeint::controlled_runge_kutta<Stepper> stepper{Checker(tolerance, tolerance)};
      odeint::integrate_times(stepper, system, x, times.begin(), times.end(), 10.0, observe);
    } else {
      throw std::runtime_error("unknown method " + method);
    }
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    std::fclose(out);
    std::printf("evaluations %ld cpu_s %.6f wall_s %.6f\n", formation.evaluations, cpu, wall);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "odeint_peer: %s\n", e.what());
    return 1;
  }
}
