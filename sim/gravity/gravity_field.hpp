#pragma once
// A static spherical-harmonic gravity field (fully normalized C̄nm, S̄nm) and the reader of
// ICGEM .gfc files (the format of the International Centre for Global Earth Models).
#include <cstddef>
#include <stdexcept>

#include <string>
#include <vector>
#include "sim/source_error.hpp"

namespace ff {

enum class TideSystem { tide_free, zero_tide, mean_tide, unknown };

struct GravityField {
  std::string model_name;  // "modelname" of the header (may be empty)
  double gm_m3_s2 = 0.0;   // the field's own GM ("earth_gravity_constant"), m^3/s^2
  double radius_m = 0.0;   // the field's reference radius, m
  int max_degree = -1;     // coefficients are present for 0 <= m <= n <= max_degree
  TideSystem tide_system = TideSystem::unknown;
  // Fully normalized coefficients (geodesy convention: no Condon-Shortley phase, mean square of
  // P̄nm cos(m lambda) over the sphere is 1), stored triangular: element (n, m) at index(n, m).
  std::vector<double> c;
  std::vector<double> s;

  static constexpr std::size_t index(int n, int m) {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 + static_cast<std::size_t>(m);
  }
  static constexpr std::size_t size_for_degree(int degree) { return index(degree + 1, 0); }
  double c_nm(int n, int m) const { return c[index(n, m)]; }
  double s_nm(int n, int m) const { return s[index(n, m)]; }
};

// A field with every coefficient zero up to `degree` (for building synthetic fields).
GravityField zero_field(std::string model_name, double gm_m3_s2, double radius_m, int degree);

// A defect in a .gfc file (or a request it cannot satisfy); what() is "FILE:LINE:COL: message",
// LINE and COL 1-based, COL pointing at the offending token. Problems that belong to no line (the
// file cannot be opened) have line() == 0 and what() "FILE: message".
class GfcError : public SourceError {
 public:
  using SourceError::SourceError;
};

// Reads a static ICGEM gravity field.
//  - Text before `begin_of_head` (if that line exists) is free comment; between it and
//    `end_of_head`, lines starting with a known keyword are read, everything else is ignored.
//    Keywords and keyword values are case-insensitive. Required: earth_gravity_constant, radius,
//    max_degree. Optional: modelname, product_type (must be gravity_field), errors (no, formal,
//    calibrated, calibrated_and_formal: the number of sigma columns after S), norm (must be
//    fully_normalized, the default), tide_system, format (icgem1.0 or icgem2.0).
//  - Data lines are `gfc n m C S [sigmas]`; numbers may use E or Fortran D exponents. Time-variable
//    entries (gfct, trnd, acos, asin, dot) are rejected: only static fields are supported.
//  - Every (n, m) with 2 <= n <= max_degree, 0 <= m <= n must appear exactly once. Rows of degree
//    0 and 1 may be omitted; an omitted one takes the geocentric default (C̄00 = 1, the rest 0).
// degree >= 0 keeps only n <= degree (the whole file is still validated) and is an error if
// degree > max_degree; degree = -1 keeps everything. Throws GfcError.
GravityField read_gfc(const std::string& path, int degree = -1);

}  // namespace ff
