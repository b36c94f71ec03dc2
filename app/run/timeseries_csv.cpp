#include "app/run/timeseries_csv.hpp"

#include "app/io/number_format.hpp"
#include "sim/units.hpp"

namespace ff {

std::string timeseries_header(std::size_t satellites) {
  std::string h = "t_tu";
  for (std::size_t k = 2; k <= satellites; ++k) {
    const std::string s = "_1" + std::to_string(k);
    h +=
        ",theta" + s + "_rad,etilde" + s + ",dist" + s + "_km,hill_x" + s + "_km,hill_y" + s + "_km,hill_z" + s + "_km";
  }
  for (std::size_t k = 1; k <= satellites; ++k) h += ",a_" + std::to_string(k) + "_km,e_" + std::to_string(k);
  return h + "\n";
}

void append_timeseries_row(std::string& out, const SampleDiagnostics& d) {
  auto field = [&out](double x) {
    out += ',';
    append_number(out, x);
  };
  append_number(out, d.t_tu);
  for (const auto& p : d.pairs) {
    field(p.theta_rad);
    field(p.etilde);
    field(units::re_to_km(p.distance));
    field(units::re_to_km(p.hill.x()));
    field(units::re_to_km(p.hill.y()));
    field(units::re_to_km(p.hill.z()));
  }
  for (const auto& s : d.satellites) {
    field(units::re_to_km(s.a));
    field(s.e);
  }
  out += '\n';
}

}  // namespace ff
