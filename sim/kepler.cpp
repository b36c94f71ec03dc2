#include "sim/kepler.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/det_math.hpp"
#include "sim/units.hpp"

namespace ff {

double wrap_two_pi(double angle_rad) {
  double x = std::fmod(angle_rad, units::two_pi);
  if (x < 0.0) x += units::two_pi;
  return x >= units::two_pi ? 0.0 : x;
}

double wrap_pi(double angle_rad) {
  double x = wrap_two_pi(angle_rad);  // [0, 2 pi)
  return x > units::pi ? x - units::two_pi : x;
}

double solve_kepler(double mean_anomaly_rad, double e) {
  // Newton on f(E) = E - e sin E - M with M reduced to (-pi, pi]; the start E = M + e sin M
  // (or pi for high e) converges monotonically for 0 <= e < 1.
  const double m = wrap_pi(mean_anomaly_rad);
  double ecc_anomaly = e < 0.8 ? m + e * det::sin(m) : (m >= 0.0 ? units::pi : -units::pi);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double f = ecc_anomaly - e * det::sin(ecc_anomaly) - m;
    const double step = f / (1.0 - e * det::cos(ecc_anomaly));
    ecc_anomaly -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(ecc_anomaly))) break;
  }
  // Return E on the same revolution as the unreduced M.
  return ecc_anomaly + (mean_anomaly_rad - m);
}

CartesianState elements_to_state(const KeplerElements& el, double mu) {
  if (!(el.e >= 0.0 && el.e < 1.0) || !(el.a > 0.0))
    throw std::domain_error("elements_to_state: need a > 0 and 0 <= e < 1");
  const double ecc_anomaly = solve_kepler(el.mean_anomaly_rad, el.e);
  const double cos_e = det::cos(ecc_anomaly), sin_e = det::sin(ecc_anomaly);
  const double b_over_a = std::sqrt(1.0 - el.e * el.e);
  // Perifocal coordinates (P towards pericentre, Q 90 deg ahead in the orbit plane).
  const double x_p = el.a * (cos_e - el.e);
  const double y_p = el.a * b_over_a * sin_e;
  const double r = el.a * (1.0 - el.e * cos_e);
  const double n_a2_over_r = std::sqrt(mu / el.a) / r * el.a;  // n a^2 / r
  const double vx_p = -n_a2_over_r * sin_e;
  const double vy_p = n_a2_over_r * b_over_a * cos_e;

  const double cw = det::cos(el.argp_rad), sw = det::sin(el.argp_rad);
  const double co = det::cos(el.raan_rad), so = det::sin(el.raan_rad);
  const double ci = det::cos(el.i_rad), si = det::sin(el.i_rad);
  const Vec3 p(co * cw - so * sw * ci, so * cw + co * sw * ci, sw * si);
  const Vec3 q(-co * sw - so * cw * ci, -so * sw + co * cw * ci, cw * si);
  return {x_p * p + y_p * q, vx_p * p + vy_p * q};
}

Vec3 eccentricity_vector(const Vec3& r, const Vec3& v, double mu) { return v.cross(r.cross(v)) / mu - r / r.norm(); }

double semi_major_axis(const Vec3& r, const Vec3& v, double mu) {
  const double energy = 0.5 * v.squaredNorm() - mu / r.norm();
  return -mu / (2.0 * energy);
}

namespace {

// Below these the node (inclination) or the pericentre (eccentricity) is undefined and set to 0.
constexpr double kSmallEccentricity = 1e-12;
constexpr double kSmallSinInclination = 1e-12;
// 1 + cos i below this (pi - i < 1.4e-6 rad) is too close to the retrograde-equatorial singularity
// of the equinoctial frame; both paths agree to ~4e-15 rad on either side of it.
constexpr double kNearRetrogradeEquatorial = 1e-12;

void require_elliptic(double a, double e) {
  if (!(a > 0.0) || !(e < 1.0) || !std::isfinite(a))
    throw std::domain_error("state is not an elliptic orbit (e >= 1 or a <= 0)");
}

}  // namespace

KeplerElements state_to_elements(const CartesianState& s, double mu) {
  const Vec3& r = s.r;
  const Vec3& v = s.v;
  const Vec3 h = r.cross(v);
  const Vec3 e_vec = eccentricity_vector(r, v, mu);
  KeplerElements el;
  el.a = semi_major_axis(r, v, mu);
  el.e = e_vec.norm();
  require_elliptic(el.a, el.e);
  const double h_norm = h.norm();
  // sqrt rather than std::hypot: only IEEE operations in the simulation (det_math.hpp); h is
  // of order one, far from overflow.
  const double h_xy = std::sqrt(h.x() * h.x() + h.y() * h.y());
  el.i_rad = det::atan2(h_xy, h.z());
  const bool equatorial = h_xy <= kSmallSinInclination * h_norm;
  // Node vector along z x h; for an equatorial orbit the x axis stands in for it.
  const Vec3 node = equatorial ? Vec3(1.0, 0.0, 0.0) : Vec3(-h.y(), h.x(), 0.0).normalized();
  el.raan_rad = equatorial ? 0.0 : wrap_two_pi(det::atan2(node.y(), node.x()));
  const Vec3 w_hat = h / h_norm;
  const Vec3 node_perp = w_hat.cross(node);  // 90 deg ahead of the node in the orbit plane
  // Argument of latitude u (angle from node to r in the direction of motion).
  const double u = det::atan2(r.dot(node_perp), r.dot(node));
  if (el.e <= kSmallEccentricity) {
    el.e = 0.0;
    el.argp_rad = 0.0;
    el.mean_anomaly_rad = wrap_two_pi(u);
    return el;
  }
  el.argp_rad = wrap_two_pi(det::atan2(e_vec.dot(node_perp), e_vec.dot(node)));
  const double nu = u - el.argp_rad;  // true anomaly
  const double ecc_anomaly = det::atan2(std::sqrt(1.0 - el.e * el.e) * det::sin(nu), el.e + det::cos(nu));
  el.mean_anomaly_rad = wrap_two_pi(ecc_anomaly - el.e * det::sin(ecc_anomaly));
  return el;
}

double mean_longitude(const Vec3& r, const Vec3& v, double mu) {
  // Equinoctial elements (Broucke & Cefola 1972), non-singular at e = 0 and i = 0:
  // lambda = F + h cos F - k sin F with F the eccentric longitude.
  const Vec3 h_vec = r.cross(v);
  const Vec3 w = h_vec.normalized();
  const double a = semi_major_axis(r, v, mu);
  const Vec3 e_vec = eccentricity_vector(r, v, mu);
  require_elliptic(a, e_vec.norm());
  // This (prograde) equinoctial frame is singular at i = pi: 1 + w_z loses its digits and is 0 at
  // i = pi exactly (0/0 below). There lambda = M + omega + Omega is itself singular (only omega - Omega
  // is defined), so take it from the classical elements, with their Omega = 0 convention at i = pi.
  if (1.0 + w.z() < kNearRetrogradeEquatorial) {
    const KeplerElements el = state_to_elements({r, v}, mu);
    return wrap_two_pi(el.mean_anomaly_rad + el.argp_rad + el.raan_rad);
  }
  const double p = w.x() / (1.0 + w.z());
  const double q = -w.y() / (1.0 + w.z());
  const double s = 1.0 / (1.0 + p * p + q * q);
  const Vec3 f = s * Vec3(1.0 - p * p + q * q, 2.0 * p * q, -2.0 * p);
  const Vec3 g = s * Vec3(2.0 * p * q, 1.0 + p * p - q * q, 2.0 * q);
  const double k = e_vec.dot(f);
  const double h = e_vec.dot(g);
  const double x1 = r.dot(f);
  const double y1 = r.dot(g);
  const double root = std::sqrt(1.0 - h * h - k * k);
  const double b = 1.0 / (1.0 + root);
  const double cos_f = k + ((1.0 - k * k * b) * x1 - h * k * b * y1) / (a * root);
  const double sin_f = h + ((1.0 - h * h * b) * y1 - h * k * b * x1) / (a * root);
  const double ecc_longitude = det::atan2(sin_f, cos_f);
  return wrap_two_pi(ecc_longitude + h * cos_f - k * sin_f);
}

}  // namespace ff
