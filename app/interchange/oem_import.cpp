#include "app/interchange/oem_import.hpp"

#include "app/interchange/oem_interpolation.hpp"
#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/ephemeris/time_scale.hpp"
#include "sim/units.hpp"

namespace ff::oem {

StateVector inertial_state_at(const Message& message, const std::filesystem::path& path, const std::string& object_name,
                              const Epoch& epoch) {
  const Segment* named = nullptr;
  const Segment* covering = nullptr;
  std::string names;
  for (const Segment& s : message.segments) {
    names += (names.empty() ? "" : ", ") + s.object_name;
    if (s.object_name != object_name) continue;
    if (!named) named = &s;
    if (!covering && covers(s, epoch)) covering = &s;
  }
  if (!named)
    throw OemError(path.string(), 1, 1, "no segment has OBJECT_NAME " + object_name + " (it has " + names + ")");
  if (!covering) {
    const Segment& s = *named;
    throw OemError(path.string(), s.line_of("START_TIME"), 1,
                   "the scenario epoch " + format_epoch_in(s.time_system, epoch, 6) + " " +
                       time_scale_name(s.time_system) + " is outside the samples of " + object_name + " (" +
                       format_epoch_in(s.time_system, s.samples.front().epoch, 6) + " .. " +
                       format_epoch_in(s.time_system, s.samples.back().epoch, 6) + ")");
  }
  const Segment& s = *covering;
  if (s.center_name != "EARTH") {
    throw OemError(path.string(), s.line_of("CENTER_NAME"), 1,
                   "CENTER_NAME " + s.center_name + ": formflight starts satellites from geocentric states (EARTH)");
  }
  const StateVector x = interpolate(s, epoch);
  if (s.ref_frame == "EME2000")
    return StateVector{dcm_eme2000_gcrf().transpose() * x.r, dcm_eme2000_gcrf().transpose() * x.v};
  if (is_earth_fixed_frame(s.ref_frame)) {
    return earth_fixed_to_inertial(x, earth_rotation_angle_rad(epoch), units::earth_rotation_rad_s);  // as exported
  }
  return x;
}

}  // namespace ff::oem
