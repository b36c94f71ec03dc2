#pragma once
// A CZML document (Cesium's JSON scene format) of a run's trajectory:
//   - "document": the clock over the run (UTC, as CZML wants; converted from TT with ERFA's
//     leap seconds), looping, at 600 s of simulated time per second;
//   - per satellite "SATk": its inertial position (referenceFrame INERTIAL, which Cesium takes as
//     ICRF axes: the simulation's GCRF axes) as samples in metres (and m/s) at offsets in seconds
//     from the epoch, interpolated by LAGRANGE or HERMITE; a point, a label and a path with a lead
//     and a trail of one orbit of satellite 1, in the renderer's colour of that satellite
//     (render/palette.hpp);
//   - per pair (1, k) "SAT1-SATk": a straight line between the two (its positions reference the
//     satellites', so Cesium draws it from the same interpolants).
// Downsampling: a satellite's position is three CZML intervals: the middle one keeps every s-th
// run sample (reaching past the interval's ends, so that Cesium's window is centred everywhere in
// it), the first and last ones keep every run sample. Two interpolations are tried: LAGRANGE
// through positions (degree d in {5, 7, ..., 15}) and HERMITE through positions and velocities
// (`cartesianVelocity`, degree d in {5, 7, ..., 15}, (d + 1) / 2 samples a window). For each the
// largest stride s is found such that the interpolant Cesium builds (the samples around the time,
// chosen as Cesium's SampledProperty chooses them) is within error_km of the run's position at
// every run sample; the one with the smallest file wins. Positions are written to 1 m, velocities
// to 0.1 mm/s and times to 1 ms (the check keeps 5 m of the bound for that).
// The document's description states the bound.
#include <string>

#include "app/interchange/trajectory.hpp"

namespace ff {

struct CzmlOptions {
  std::string title;
  double error_km = 0.1;
};

struct CzmlReport {
  std::size_t samples_kept = 0;  // over all satellites
  double worst_error_km = 0.0;   // the largest error found at the run's samples
};

// Throws std::invalid_argument for an empty trajectory or a non-positive error bound.
std::string write_czml(const Trajectory& trajectory, const CzmlOptions& options, CzmlReport* report = nullptr);

}  // namespace ff
