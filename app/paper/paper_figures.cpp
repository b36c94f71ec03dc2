// The paper's figures (see paper_figures.hpp; docs/PAPER.md says what each one shows).
#include "app/paper/paper_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "app/paper/paper_findings.hpp"
#include "sim/diagnostics/relative_motion.hpp"
#include "sim/kepler.hpp"
#include "sim/theory/theory.hpp"
#include "sim/units.hpp"

namespace ff::paper {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Rgb kRed{200, 30, 30}, kBlue{30, 80, 200}, kBlack{0, 0, 0}, kGreen{20, 140, 60}, kOrange{230, 130, 0},
    kPurple{120, 50, 160}, kGrey{110, 110, 110};

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char text[1200];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

// theta(t) of a run inside [t0, t1] (tu), time in days.
Series theta_series(const ExperimentResult& r, double t0, double t1, std::string label, Rgb color, double width = 1.4) {
  Series s{std::move(label), color, false, width};
  for (std::size_t k = 0; k < r.t_tu.size(); ++k) {
    if (r.t_tu[k] < t0 || r.t_tu[k] > t1) continue;
    s.x.push_back(r.t_tu[k] / units::day_tu);
    s.y.push_back(1e3 * r.theta_rad[k]);
  }
  return s;
}

// Every `stride`-th sample of a series against time in days.
Series decimated(const std::vector<double>& t_tu, const std::vector<double>& y, std::size_t stride, std::string label,
                 Rgb color, double width) {
  Series s{std::move(label), color, false, width};
  for (std::size_t k = 0; k < y.size(); k += stride) {
    s.x.push_back(t_tu[k] / units::day_tu);
    s.y.push_back(y[k]);
  }
  return s;
}

// A relative orbit as a polyline: along-track (x axis) against radial or cross-track (y axis).
void append_curve(Series& s, const RelativeCurve& c, bool cross_track) {
  for (std::size_t j = 0; j < c.x_km.size(); ++j) {
    s.x.push_back(c.y_km[j]);
    s.y.push_back(cross_track ? c.z_km[j] : c.x_km[j]);
  }
  s.x.push_back(kNaN);  // break before the next curve
  s.y.push_back(kNaN);
}

Figure fig1() {
  // Two-body, co-planar: satellite 1 circular, satellite 2 with e = 0.01 and mean longitude
  // lambda_1 + theta, a = 7000 km; r_2 - r_1 in satellite 1's Hill frame over one orbit.
  Figure f{"fig01_relative_motion_theta", "", 1400, 700};
  PlotSpec p{"along-track offset (km)", "radial offset (km)", "Relative motion for theta = -2e, -e, 0, e, 2e"};
  p.equal_aspect = true;
  p.legend_outside = true;
  const double a = units::km_to_re(7000.0), e = 0.01;
  const Rgb colors[] = {kBlue, kGreen, kBlack, kOrange, kRed};
  const double multiples[] = {-2.0, -1.0, 0.0, 1.0, 2.0};
  for (int c = 0; c < 5; ++c) {
    const double theta = multiples[c] * e;
    Series s{multiples[c] == 0.0 ? std::string("theta = 0") : format("theta = %+.0fe", multiples[c]), colors[c], false,
             2.0};
    for (int k = 0; k <= 400; ++k) {
      const double lambda = units::two_pi * k / 400.0;
      const CartesianState s1 = elements_to_state({a, 0.0, 0.0, 0.0, 0.0, lambda});
      const CartesianState s2 = elements_to_state({a, e, 0.0, 0.0, 0.0, lambda + theta});
      const Vec3 h = HillFrame::of(s1.r, s1.v).components(s2.r - s1.r);
      s.x.push_back(units::re_to_km(h.y()));
      s.y.push_back(units::re_to_km(h.x()));
    }
    p.series.push_back(std::move(s));
  }
  Series origin("satellite 1", kBlack, true, 1.6);
  origin.x = {0.0};
  origin.y = {0.0};
  p.series.push_back(std::move(origin));
  f.panels.push_back(std::move(p));
  f.caption =
      "Fig. 1. Relative motion of satellite 2 in the frame that rotates with satellite 1 (the dot at the origin), "
      "two-body motion, satellite 1 circular, satellite 2 with e = 0.01, a = 7000 km, mean longitude difference "
      "theta = 0, +-e, +-2e (exact Kepler positions, not the linearized formula).";
  return f;
}

Figure theta_figure(std::string name, std::string title, std::vector<Series> series, std::string caption) {
  Figure f{std::move(name), std::move(caption), 1200, 650};
  PlotSpec p{"time (days)", "theta (mrad)", std::move(title), std::move(series)};
  p.zero_line = true;
  p.legend_headroom = 0.3;
  f.panels.push_back(std::move(p));
  return f;
}

Figure orbit_figure(std::string name, std::string title, const ExperimentResult& r, bool cross_track,
                    std::string caption) {
  Figure f{std::move(name), std::move(caption), 1400, 700};
  PlotSpec p{"along-track offset (km)", cross_track ? "cross-track offset (km)" : "radial offset (km)",
             std::move(title)};
  p.equal_aspect = !cross_track;
  p.legend_outside = true;
  Series pos{"", kRed, false, 0.6}, neg{"", kBlue, false, 0.6};
  int n_pos = 0, n_neg = 0;
  for (const RelativeCurve& c : r.curves) {
    if (c.theta_rad > 0.0) append_curve(pos, c, cross_track), ++n_pos;
    else append_curve(neg, c, cross_track), ++n_neg;
  }
  pos.label = format("theta > 0 maxima (%.0f)", n_pos);
  neg.label = format("theta < 0 minima (%.0f)", n_neg);
  p.series = {pos, neg};
  f.panels.push_back(std::move(p));
  return f;
}

const RelativeCurve* first_curve(const ExperimentResult& r, bool positive) {
  for (const RelativeCurve& c : r.curves)
    if ((c.theta_rad > 0.0) == positive) return &c;
  return nullptr;
}

}  // namespace

std::vector<Figure> paper_figures(const std::vector<ExperimentResult>& results) {
  const ExperimentResult& full = find_result(results, "full_i30");
  const ExperimentResult& j2 = find_result(results, "j2_i30");
  const ExperimentResult& two_body = find_result(results, "twobody_i30");
  const ExperimentResult& one = find_result(results, "full_i30_one");
  const ExperimentResult& tri = find_result(results, "triangle_j2");
  const double span = full.spec.duration_tu;
  const double days = units::day_tu;
  std::vector<Figure> figures;
  figures.push_back(fig1());

  // Fig. 2: the last 1.5 months of the run (the paper: after about 2.5 years of 2.6).
  const double window2 = std::min(45.66 * days, 0.5 * span);
  figures.push_back(theta_figure(
      "fig02_theta_full_vs_j2", "theta: full field against J2, last 1.5 months of the run",
      {theta_series(j2, span - window2, span, "J2 only", kBlue, 2.6),
       theta_series(full, span - window2, span, "36x36 + Sun + Moon", kRed, 1.2)},
      format(
          "Fig. 2. Mean longitude difference theta over the last %.1f days of a %.0f tu (%.2f year) run, i = 30 deg, "
          "delta_a = 1 km, e = 0.01, eps = 1e-6 g, two thrusters: 36x36 EGM96 + Sun + Moon (red) against J2 only "
          "(blue, drawn wider underneath).",
          window2 / days, span, span / units::julian_year_tu)));

  // Fig. 3: the first three months, full field against two-body.
  const double window3 = std::min(91.3 * days, span);
  figures.push_back(theta_figure(
      "fig03_theta_full_vs_two_body", "theta: full field against two-body, first three months",
      {theta_series(two_body, 0.0, window3, "two-body", kBlue, 1.4),
       theta_series(full, 0.0, window3, "36x36 + Sun + Moon", kRed, 1.4)},
      format("Fig. 3. theta over the first %.1f days, i = 30 deg, delta_a = 1 km: 36x36 + Sun + Moon (red) against the "
             "point-mass (two-body) field (blue), both with two thrusters of 1e-6 g.",
             window3 / days)));

  // Fig. 4: both against the harmonic prediction theta = theta'(0)/omega sin(omega t).
  const double window4 = std::min(3000.0, span);
  const double omega = units::two_pi / two_body.pairs.front().theta_period_analytic_tu;
  Series analytic{"analytic (harmonic)", kBlack, false, 1.6};
  analytic.dashed = true;
  for (int k = 0; k <= 3000; ++k) {
    const double t = window4 * k / 3000.0;
    analytic.x.push_back(t / days);
    analytic.y.push_back(1e3 * two_body.theta_dot0_rad_tu / omega * std::sin(omega * t));
  }
  figures.push_back(theta_figure(
      "fig04_theta_periods", "theta: full field, two-body and the analytic prediction",
      {theta_series(full, 0.0, window4, "36x36 + Sun + Moon ('True')", kRed, 1.4),
       theta_series(two_body, 0.0, window4, "two-body ('2B')", kBlue, 1.4), analytic},
      format(
          "Fig. 4. theta over %.0f tu: 36x36 + Sun + Moon (red), two-body (blue) and the harmonic solution of the "
          "averaged theory, theta'(0)/omega sin(omega t) with omega^2 = 1.711 eps/(a etilde) and theta'(0) = n2 - n1 "
          "of the initial osculating orbits (black, dashed; period %.1f tu).",
          window4, units::two_pi / omega)));

  // Fig. 5: relative orbits at the first maximum and the first minimum of theta.
  {
    Figure f{"fig05_extreme_orbits", "", 1400, 700};
    PlotSpec p{"along-track offset (km)", "radial offset (km)", "Relative orbits at extreme theta"};
    p.equal_aspect = true;
    p.legend_outside = true;
    struct Pick {
      const ExperimentResult* r;
      bool positive;
      const char* label;
      Rgb color;
    };
    for (const Pick& pick :
         {Pick{&full, true, "full field, theta max", kRed}, Pick{&full, false, "full field, theta min", kOrange},
          Pick{&two_body, true, "two-body, theta max", kBlue},
          Pick{&two_body, false, "two-body, theta min", kPurple}}) {
      Series s{pick.label, pick.color, false, 1.8};
      if (const RelativeCurve* c = first_curve(*pick.r, pick.positive)) append_curve(s, *c, false);
      p.series.push_back(std::move(s));
    }
    f.panels.push_back(std::move(p));
    f.caption =
        "Fig. 5. Satellite 2 in satellite 1's co-rotating frame over one orbit centred on the first maximum and the "
        "first minimum of the orbit-averaged theta, i = 30 deg, delta_a = 1 km: 36x36 + Sun + Moon (red, orange) "
        "against two-body (blue, purple).";
    figures.push_back(std::move(f));
  }

  // Fig. 6: e_1, e_2 and etilde over the whole run (about 20000 points per curve).
  {
    const std::size_t stride = std::max<std::size_t>(1, full.t_tu.size() / 20000);
    Figure f{"fig06_eccentricities", "", 1200, 650};
    PlotSpec p{"time (days)", "eccentricity", "Individual and relative eccentricities"};
    p.series = {decimated(full.t_tu, full.e1, stride, "e_1", kBlue, 1.0),
                decimated(full.t_tu, full.e2, stride, "e_2", kGreen, 1.0),
                decimated(full.t_tu, full.etilde, stride, "etilde = |e_2 - e_1|", kRed, 1.6)};
    p.y_min = 0.0;
    p.y_max = 0.03;
    f.panels.push_back(std::move(p));
    f.caption = format(
        "Fig. 6. Osculating eccentricities e_1, e_2 and the relative eccentricity etilde = |e_2 - e_1| over %.0f tu, "
        "36x36 + Sun + Moon, i = 30 deg, delta_a = 1 km, e_k = 0.01 with omega differing by 180 deg (every %.0fth "
        "sample of 0.5 tu).",
        span, static_cast<double>(stride));
    figures.push_back(std::move(f));
  }

  // Fig. 7: F_n''(0) against n.
  {
    Figure f{"fig07_second_derivative_vs_power", "", 1200, 650};
    PlotSpec p{"power n of R12 = eps_n Delta^n", "F_n''(0) (dimensionless)",
               "d2/dtheta2 of etilde^(2-n) <Delta^n> at theta = 0 (a = 1)"};
    p.log_y = true;
    p.y_min = 1e-4;
    p.y_max = 100.0;
    Series s{"F_n''(0) (trapezoid quadrature)", kBlue, false, 2.0};
    for (int k = -200; k <= 200; ++k) {
      if (k == 0) {  // Delta^0 exerts no force; F_n''(0) -> 0 like n^2 (log axis: the line breaks)
        s.x.push_back(0.0);
        s.y.push_back(kNaN);
        continue;
      }
      const double n = k / 50.0;
      s.x.push_back(n);
      s.y.push_back(theory::d2_by_power(n));
    }
    p.series.push_back(std::move(s));
    f.panels.push_back(std::move(p));
    f.caption =
        "Fig. 7. F_n''(0), the second theta-derivative of etilde^(2-n) <Delta^n> at theta = 0 (a = 1), against the "
        "power n of R12 = eps_n Delta^n, from -4 to 4 in steps of 0.02; positive for every n != 0 (it vanishes like "
        "n^2 at n = 0, where Delta^0 exerts no force).";
    figures.push_back(std::move(f));
  }

  const std::string every =
      " One orbital period of satellite 1 centred on every maximum of |orbit-averaged theta| over %.0f tu, i = 30 deg, "
      "delta_a = 1 km, eps = 1e-6 g: %.0f curves (the paper: more than 1400, plotting rule not stated).";
  figures.push_back(
      orbit_figure("fig08_curves_full_xy", "36x36 + Sun + Moon, two thrusters (xy)", full, false,
                   format(("Fig. 8. Potential up to J36 + Sun + Moon, xy-motion (along-track, radial), two "
                           "thrusters." +
                           every)
                              .c_str(),
                          span, static_cast<double>(full.curves.size()))));
  figures.push_back(orbit_figure("fig09_curves_j2_xy", "J2 only, two thrusters (xy)", j2, false,
                                 format(("Fig. 9. J2 only, xy-motion, two thrusters." + every).c_str(), span,
                                        static_cast<double>(j2.curves.size()))));
  figures.push_back(
      orbit_figure("fig10_curves_full_one_thruster_xy", "36x36 + Sun + Moon, one thruster (xy)", one, false,
                   format(("Fig. 10. Potential up to J36 + Sun + Moon, xy-motion, one thruster (satellite "
                           "2)." +
                           every)
                              .c_str(),
                          span, static_cast<double>(one.curves.size()))));
  figures.push_back(orbit_figure(
      "fig11_curves_full_xz", "36x36 + Sun + Moon, two thrusters (xz)", full, true,
      format(("Fig. 11. Potential up to J36 + Sun + Moon, xz-motion (along-track, cross-track "
              "with respect to satellite 1's osculating plane; the cross-track axis is stretched), two thrusters." +
              every)
                 .c_str(),
             span, static_cast<double>(full.curves.size()))));

  // Fig. 12: the triangle around its barycentre, dots growing with time.
  {
    Figure f{"fig12_triangle", "", 1400, 600};
    PlotSpec p{"along-track offset from the barycentre (km)", "radial offset from the barycentre (km)",
               "Three satellites around their barycentre"};
    p.equal_aspect = true;
    p.legend_outside = true;
    const Rgb colors[] = {kRed, kBlue, kGreen};
    const std::size_t n_snap = tri.snapshots.size();
    for (std::size_t k = 0; k < 3; ++k) {
      Series s{format("satellite %.0f", static_cast<double>(k + 1)), colors[k], true, 0.5};
      for (std::size_t j = 0; j < n_snap; ++j) {
        s.x.push_back(tri.snapshots[j][k][1]);
        s.y.push_back(tri.snapshots[j][k][0]);
        s.sizes.push_back(0.25 +
                          0.9 * static_cast<double>(j) / static_cast<double>(std::max<std::size_t>(1, n_snap - 1)));
      }
      p.series.push_back(std::move(s));
    }
    // The triangle itself at the first and at the last snapshot.
    for (const bool last : {false, true}) {
      if (n_snap == 0) break;
      const auto& snap = tri.snapshots[last ? n_snap - 1 : 0];
      Series t(last ? "triangle at the end" : "triangle at the start", last ? kBlack : kGrey, false, 1.6);
      t.dashed = !last;
      for (std::size_t k = 0; k <= snap.size(); ++k) {
        t.x.push_back(snap[k % snap.size()][1]);
        t.y.push_back(snap[k % snap.size()][0]);
      }
      p.series.push_back(std::move(t));
    }
    f.panels.push_back(std::move(p));
    f.caption = format(
        "Fig. 12. Three satellites (recipe: a + (k-1) km, omega + (k-1) 120 deg, M - (k-1) 120 deg, e = 0.01, i = 30 "
        "deg), J2, thrusters of 1e-6 g along the mean direction away from the other two, dop853; positions relative to "
        "the barycentre in the barycentre's co-rotating frame at %.0f instants over %.0f tu, dots growing with time "
        "(small: "
        "start, large: end); the triangle at the first snapshot (grey, dashed) and at the last (black).",
        static_cast<double>(n_snap), tri.spec.duration_tu);
    figures.push_back(std::move(f));
  }
  return figures;
}

}  // namespace ff::paper
