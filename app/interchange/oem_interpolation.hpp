#pragma once
// The state of an OEM segment between its samples, interpolated as the segment says:
//   HERMITE degree d: the polynomial of degree 2m - 1 through the positions and velocities of the
//     m = (d + 1) / 2 samples nearest the epoch (at least 2), for d odd the degree written; the
//     velocity is its derivative. It uses what an OEM holds best: each sample's velocity is the
//     derivative of its position, so m samples give twice the conditions.
//   LAGRANGE degree n: the polynomials of degree n through the positions of n + 1 samples, and
//     separately through their velocities (as the standard's readers do).
//   LINEAR: LAGRANGE of degree 1.
//   none given: HERMITE of degree 7.
// The samples are the ones around the epoch (the epoch in the middle of the window, the window
// pushed inward at the segment's ends; fewer when the segment has fewer samples). Times are
// seconds from the window's middle sample, so long segments lose no resolution.
#include "app/interchange/oem_message.hpp"
#include "sim/ephemeris/reference_frame.hpp"

namespace ff::oem {

inline constexpr int kDefaultHermiteDegree = 7;

// True when epoch lies in [first sample, last sample] (the interval the data cover).
bool covers(const Segment& segment, const Epoch& epoch);

// The state at `epoch` (TT) in km and km/s, in the segment's frame. Throws std::out_of_range
// unless covers(segment, epoch).
StateVector interpolate(const Segment& segment, const Epoch& epoch);

// An estimate of the largest position error of HERMITE degree `degree` between the samples:
// at the middles of up to `checks` sample intervals spread over the segment, the distance between
// that interpolant and the HERMITE interpolant of degree + 4 (whose error is far smaller when
// the samples resolve the orbit). km.
double hermite_error_estimate_km(const Segment& segment, int degree, int checks = 256);

}  // namespace ff::oem
