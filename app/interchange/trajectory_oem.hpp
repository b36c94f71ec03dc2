#pragma once
// An OEM of a run's trajectory: one segment per satellite (OBJECT_NAME SATk, OBJECT_ID
// FORMFLIGHT-k), in TT, in the frame asked for:
//   GCRF: the simulation's own inertial frame (sim/ephemeris/reference_frame.hpp says why it is GCRF);
//   EME2000: GCRF turned by the IAU 2000 frame bias;
//   ITRF: the model's Earth-fixed frame (rotation about the inertial z axis by the IAU 2000 Earth
//     rotation angle of each sample's date, the angle that the model's field starts from; the
//     field then turns at the paper's n_E, 5e-5 rad a year away from it), written as REF_FRAME
//     ITRF2000 with a comment that says it is the model's frame. The importer (oem_import.hpp)
//     uses the same angle, so an ITRF file imports back exactly.
// Version 1.0 has no GCRF: its inertial segments say ICRF (the same axes; the centre is EARTH).
// Each segment's INTERPOLATION is HERMITE with the smallest odd degree (3..15) whose estimated
// error (hermite_error_estimate_km) is at most kTargetErrorKm; the estimate is written in a
// comment, and docs/INTERCHANGE.md gives the measured errors.
#include <string>
#include <vector>

#include "app/interchange/oem_message.hpp"
#include "app/interchange/trajectory.hpp"

namespace ff {

enum class OemFrame { gcrf, eme2000, itrf };

inline constexpr double kTargetErrorKm = 1e-6;  // 1 mm

struct OemExportOptions {
  OemFrame frame = OemFrame::gcrf;
  std::string version = "2.0";
  std::string creation_date;          // UTC, "YYYY-MM-DDThh:mm:ss"
  std::vector<std::string> comments;  // header comments: title, model, thrust law, tool
};

// Throws std::invalid_argument for an empty trajectory or a bad version.
oem::Message trajectory_oem(const Trajectory& trajectory, const OemExportOptions& options);

// The steps of trajectory_oem, for writers that take the samples as a run makes them: the message
// with each segment's fixed metadata and no samples; the sample of a state (R_E, R_E / tu, at
// t_tu from the epoch) in the frame; and a segment completed once its samples are in
// (START/STOP_TIME, the interpolation and its comment; throws std::invalid_argument when empty).
oem::Message trajectory_oem_without_samples(std::size_t satellites, const OemExportOptions& options);
oem::Sample trajectory_sample(OemFrame frame, const Epoch& epoch, double t_tu, const Vec3& r, const Vec3& v);
void finish_trajectory_segment(oem::Segment& segment);

// "GCRF", "EME2000", "ITRF" (the --oem-frame names).
const char* oem_frame_name(OemFrame frame);

// The object names of trajectory_oem: "SAT1", "SAT2", ...
std::string satellite_object_name(std::size_t k);

// CREATION_DATE: SOURCE_DATE_EPOCH (seconds since 1970-01-01 UTC, an integer) when given,
// else the scenario epoch in UTC, so that the same inputs give the same bytes. Throws
// std::invalid_argument for a SOURCE_DATE_EPOCH that is not a non-negative integer.
std::string creation_date(const char* source_date_epoch, const Epoch& scenario_epoch);

}  // namespace ff
