#include "sim/ephemeris/earth_rotation.hpp"

#include <erfa.h>

namespace ff {

double earth_rotation_angle_rad(const Epoch& epoch) {
  // UT1 as a two-part Julian date (ERFA accepts any split of the date between the two parts).
  return eraEra00(epoch.jd1_tt, epoch.jd2_tt - tt_minus_ut1_s / units::seconds_per_day);
}

}  // namespace ff
