#include "app/interchange/trajectory_oem.hpp"

#include <erfa.h>

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "app/interchange/oem_interpolation.hpp"
#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/ephemeris/reference_frame.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

constexpr int kMinDegree = 3;
constexpr int kMaxDegree = 15;

std::string error_text(double km) {
  char text[48];
  std::snprintf(text, sizeof text, "%.2g km", km);
  return text;
}

// The frame's REF_FRAME value for the message version.
std::string ref_frame(OemFrame frame, const std::string& version) {
  switch (frame) {
    case OemFrame::gcrf: return version == "1.0" ? "ICRF" : "GCRF";
    case OemFrame::eme2000: return "EME2000";
    case OemFrame::itrf: return "ITRF2000";
  }
  return "?";
}

}  // namespace

const char* oem_frame_name(OemFrame frame) {
  switch (frame) {
    case OemFrame::gcrf: return "GCRF";
    case OemFrame::eme2000: return "EME2000";
    case OemFrame::itrf: return "ITRF";
  }
  return "?";
}

std::string satellite_object_name(std::size_t k) { return "SAT" + std::to_string(k + 1); }

oem::Sample trajectory_sample(OemFrame frame, const Epoch& epoch, double t_tu, const Vec3& r, const Vec3& v) {
  StateVector x{r, v};
  const Epoch at = epoch_plus_tu(epoch, t_tu);
  if (frame == OemFrame::eme2000) {
    x = StateVector{dcm_eme2000_gcrf() * r, dcm_eme2000_gcrf() * v};
  } else if (frame == OemFrame::itrf) {
    x = inertial_to_earth_fixed(x, earth_rotation_angle_rad(at), units::earth_rotation_rad_tu);
  }
  oem::Sample s;
  s.epoch = at;
  s.r_km = x.r * units::earth_radius_km;
  s.v_kmps = x.v * units::velocity_unit_kmps;
  return s;
}

oem::Message trajectory_oem_without_samples(std::size_t satellites, const OemExportOptions& options) {
  oem::Message m;
  m.version = options.version;
  m.header_comments = options.comments;
  m.creation_date = options.creation_date;
  m.originator = "formflight";
  for (std::size_t k = 0; k < satellites; ++k) {
    oem::Segment s;
    s.object_name = satellite_object_name(k);
    s.object_id = "FORMFLIGHT-" + std::to_string(k + 1);
    s.ref_frame = ref_frame(options.frame, options.version);
    s.time_system = TimeScale::tt;
    if (options.frame == OemFrame::gcrf && options.version == "1.0") {
      s.comments.push_back("ICRF axes centred at the Earth: the GCRF, the simulation's inertial frame");
    } else if (options.frame == OemFrame::itrf) {
      s.comments.push_back("Earth-fixed frame of the model: rotation about the inertial z axis by the IAU 2000 Earth");
      s.comments.push_back(
          "rotation angle of each date (UT1 = TT - 69.184 s), velocities with n_E = 7.292115e-5 rad/s;");
      s.comments.push_back("no precession, nutation or polar motion, so not a realisation of the ITRS");
    }
    m.segments.push_back(std::move(s));
  }
  return m;
}

void finish_trajectory_segment(oem::Segment& s) {
  if (s.samples.empty()) throw std::invalid_argument("the run kept no trajectory samples");
  s.start_time = s.samples.front().epoch;
  s.stop_time = s.samples.back().epoch;
  s.interpolation = oem::Interpolation::hermite;
  double estimate = 0.0;
  for (int degree = kMinDegree; degree <= kMaxDegree; degree += 2) {
    s.interpolation_degree = degree;
    estimate = oem::hermite_error_estimate_km(s, degree);
    if (estimate <= kTargetErrorKm) break;
  }
  s.comments.push_back("HERMITE degree " + std::to_string(s.interpolation_degree) + ": estimated interpolation error " +
                       error_text(estimate) + " (against degree " + std::to_string(s.interpolation_degree + 4) + ")");
}

oem::Message trajectory_oem(const Trajectory& tr, const OemExportOptions& options) {
  if (tr.samples() == 0 || tr.satellites == 0) throw std::invalid_argument("the run kept no trajectory samples");
  oem::Message m = trajectory_oem_without_samples(tr.satellites, options);
  for (std::size_t k = 0; k < tr.satellites; ++k) {
    oem::Segment& s = m.segments[k];
    s.samples.reserve(tr.samples());
    for (std::size_t i = 0; i < tr.samples(); ++i)
      s.samples.push_back(trajectory_sample(options.frame, tr.epoch, tr.t_tu[i], tr.position(i, k), tr.velocity(i, k)));
    finish_trajectory_segment(s);
  }
  return m;
}

std::string creation_date(const char* source_date_epoch, const Epoch& scenario_epoch) {
  if (source_date_epoch == nullptr || *source_date_epoch == '\0') {
    return format_epoch_in(TimeScale::utc, scenario_epoch, 0);
  }
  const std::string_view text(source_date_epoch);
  long long seconds = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  if (error != std::errc{} || end != text.data() + text.size() || seconds < 0) {
    throw std::invalid_argument("SOURCE_DATE_EPOCH must be a non-negative integer, got '" + std::string(text) + "'");
  }
  // Unix time counts days of 86400 s (no leap seconds): the date is the day count from 1970-01-01.
  int year = 0, month = 0, day = 0;
  double fraction = 0.0;
  eraJd2cal(2440587.5, static_cast<double>(seconds / 86400), &year, &month, &day, &fraction);
  const long long s = seconds % 86400;
  char out[40];
  std::snprintf(out, sizeof out, "%04d-%02d-%02dT%02lld:%02lld:%02lld", year, month, day, s / 3600, s / 60 % 60,
                s % 60);
  return out;
}

}  // namespace ff
