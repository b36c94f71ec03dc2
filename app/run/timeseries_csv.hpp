#pragma once
// timeseries.csv: the header for n satellites and one row of a sample's diagnostics, numbers in
// their shortest round-trip form (app/io/number_format.hpp).
#include <cstddef>
#include <string>

#include "sim/diagnostics/sample_diagnostics.hpp"

namespace ff {

// The CSV header of timeseries.csv for n satellites, and one row.
std::string timeseries_header(std::size_t satellites);
void append_timeseries_row(std::string& out, const SampleDiagnostics& d);

}  // namespace ff
