#include "sim/ephemeris/ephemeris.hpp"

#include <erfa.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/det_math.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/ephemeris/solar_system_series.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

// Piece lengths and series lengths, chosen by measurement (ephemeris.hpp): at these the
// truncation error is far below the rounding noise of the ERFA functions.
constexpr double sun_piece_days = 2.0;
constexpr int sun_coefficients = 10;
constexpr double moon_piece_days = 1.0;
constexpr int moon_coefficients = 12;
static_assert(sun_coefficients <= ChebyshevEphemeris::max_coefficients);
static_assert(moon_coefficients <= ChebyshevEphemeris::max_coefficients);

// Piece indices beyond 2^31 (millions of years) mean a broken time argument.
constexpr double max_piece_index = 2147483648.0;

constexpr double re_per_au = units::au_km / units::earth_radius_km;

Vec3 au_to_re(const double p_au[3]) { return Vec3(p_au[0], p_au[1], p_au[2]) * re_per_au; }

}  // namespace

Vec3 geocentric_position(Body body, const Epoch& date_tt) {
  double p_au[3];
  if (body == Body::moon) moon_geocentric_au(date_tt.jd1_tt, date_tt.jd2_tt, p_au);
  else sun_geocentric_au(date_tt.jd1_tt, date_tt.jd2_tt, p_au);
  return au_to_re(p_au);
}

bool within_ephemeris_range(const Epoch& date_tt) {
  int year = 0;
  int month = 0;
  int day = 0;
  double day_fraction = 0.0;
  if (!std::isfinite(date_tt.jd1_tt) || !std::isfinite(date_tt.jd2_tt)) return false;
  if (eraJd2cal(date_tt.jd1_tt, date_tt.jd2_tt, &year, &month, &day, &day_fraction) != 0) return false;
  return year >= kEphemerisFirstYear && year <= kEphemerisLastYear;
}

std::string ephemeris_range_text() {
  return std::to_string(kEphemerisFirstYear) + "-01-01 to " + std::to_string(kEphemerisLastYear) + "-12-31 TT";
}

ChebyshevEphemeris::ChebyshevEphemeris(Body body, const Epoch& epoch)
    : body_(body),
      epoch_(epoch),
      piece_tu_(units::days_to_tu(body == Body::sun ? sun_piece_days : moon_piece_days)),
      coefficient_count_(body == Body::sun ? sun_coefficients : moon_coefficients) {
  if (!within_ephemeris_range(epoch)) {
    throw std::invalid_argument("ephemeris epoch JD(TT) " + std::to_string(epoch.jd1_tt + epoch.jd2_tt) +
                                " is outside " + ephemeris_range_text() +
                                ", the range over which ERFA states the accuracy of its Sun and Moon positions");
  }
  const int n = coefficient_count_;
  for (int m = 0; m < n; ++m) {
    for (int j = 0; j < n; ++j) cos_table_[m][j] = det::cos(units::pi * m * (j + 0.5) / n);
  }
}

void ChebyshevEphemeris::build(Piece& piece, std::int64_t index) const {
  const int n = coefficient_count_;
  const double start_tu = static_cast<double>(index) * piece_tu_;
  const double half_tu = 0.5 * piece_tu_;
  std::array<Vec3, max_coefficients> node_positions;
  for (int j = 0; j < n; ++j) {
    // Node x_j = cos(pi (j + 1/2) / n) of [-1, 1], mapped onto the piece.
    const double node_tu = start_tu + half_tu * (1.0 + cos_table_[1][j]);
    node_positions[j] = geocentric_position(body_, epoch_plus_tu(epoch_, node_tu));
  }
  // c_m = (2/n) sum_j f(x_j) T_m(x_j), summed in a fixed order.
  for (int axis = 0; axis < 3; ++axis) {
    for (int m = 0; m < n; ++m) {
      double sum = 0.0;
      for (int j = 0; j < n; ++j) sum += node_positions[j][axis] * cos_table_[m][j];
      piece.coefficients[axis][m] = (m == 0 ? 1.0 : 2.0) * sum / n;
    }
  }
  piece.index = index;
  ++pieces_built_;
}

Vec3 ChebyshevEphemeris::position(double t_tu) const {
  const double index_real = std::floor(t_tu / piece_tu_);
  if (!(std::abs(index_real) < max_piece_index)) return Vec3::Constant(std::nan(""));
  const auto index = static_cast<std::int64_t>(index_real);
  Piece& piece = pieces_[static_cast<std::size_t>(((index % slot_count) + slot_count) % slot_count)];
  if (piece.index != index) build(piece, index);

  const double x = 2.0 * (t_tu - index_real * piece_tu_) / piece_tu_ - 1.0;
  const double two_x = 2.0 * x;
  Vec3 r;
  for (int axis = 0; axis < 3; ++axis) {
    // Clenshaw's recurrence for sum_m c_m T_m(x).
    const auto& c = piece.coefficients[axis];
    double b1 = 0.0;
    double b2 = 0.0;
    for (int m = coefficient_count_ - 1; m >= 1; --m) {
      const double b0 = two_x * b1 - b2 + c[m];
      b2 = b1;
      b1 = b0;
    }
    r[axis] = x * b1 - b2 + c[0];
  }
  return r;
}

}  // namespace ff
