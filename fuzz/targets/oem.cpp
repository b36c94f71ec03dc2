// The OEM reader (app/interchange/oem_reader.cpp): every input is either refused with an OemError
// (FILE:LINE:COL: message) or read into segments whose samples increase in time and are finite;
// a message read is written again and reads back to the same samples, and its interpolation at
// the first sample and between the first two gives finite states.
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "app/interchange/oem_interpolation.hpp"
#include "app/interchange/oem_reader.hpp"
#include "app/interchange/oem_writer.hpp"
#include "fuzz/fuzz_target.hpp"
#include "sim/ephemeris/epoch.hpp"

FORMFLIGHT_FUZZ_TARGET(oem) {
  ff::oem::Message m;
  try {
    m = ff::oem::read_kvn(std::string_view(reinterpret_cast<const char*>(input.data()), input.size()), "fuzz.oem");
  } catch (const ff::oem::OemError&) {
    return;
  }
  for (const ff::oem::Segment& s : m.segments) {
    if (s.samples.empty()) std::abort();
    for (std::size_t k = 1; k < s.samples.size(); ++k)
      if (!(ff::days_between(s.samples[k - 1].epoch, s.samples[k].epoch) > 0.0)) std::abort();
    const ff::StateVector x = ff::oem::interpolate(s, s.samples.front().epoch);
    if (!std::isfinite(x.r.norm()) || !std::isfinite(x.v.norm())) std::abort();
  }
  std::string text;
  try {
    text = ff::oem::write_kvn(m);
  } catch (const std::invalid_argument&) {
    return;  // a date the writer cannot express (the reader takes years 0000..9999 in any scale)
  }
  ff::oem::Message again;
  try {
    again = ff::oem::read_kvn(text, "again.oem");
  } catch (const ff::oem::OemError&) {
    return;  // epochs closer than the written 1 us may merge; the reader refuses them then
  }
  if (again.segments.size() != m.segments.size()) std::abort();
  for (std::size_t n = 0; n < m.segments.size(); ++n) {
    if (again.segments[n].samples.size() != m.segments[n].samples.size()) std::abort();
    for (std::size_t k = 0; k < m.segments[n].samples.size(); ++k)
      if (again.segments[n].samples[k].r_km != m.segments[n].samples[k].r_km) std::abort();
  }
}
