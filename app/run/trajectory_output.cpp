#include "app/run/trajectory_output.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "app/interchange/czml_writer.hpp"
#include "app/interchange/oem_writer.hpp"
#include "app/io/atomic_file.hpp"
#include "sim/ephemeris/epoch.hpp"

namespace ff {

namespace {

// Comment lines of at most ~100 characters, cut at blanks.
void wrap(std::vector<std::string>& lines, const std::string& label, const std::string& text) {
  std::string line = label;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(pos, end - pos);
    if (line.size() + word.size() + 1 > 100 && line.size() > label.size()) {
      lines.push_back(line);
      line = "  ";
    }
    if (!line.empty() && line.back() != ' ') line += ' ';
    line += word;
    pos = end + 1;
  }
  lines.push_back(line);
}

void check_folder(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw std::invalid_argument(option + " " + path + ": the folder " + parent.string() + " does not exist");
  }
}

}  // namespace

OemFrame oem_frame_named(const std::string& name) {
  if (name == "EME2000") return OemFrame::eme2000;
  if (name == "ITRF") return OemFrame::itrf;
  return OemFrame::gcrf;
}

void check_trajectory_outputs(const TrajectoryOutputOptions& o) {
  check_folder("--oem", o.oem_path);
  check_folder("--czml", o.czml_path);
  if (o.any()) creation_date(std::getenv("SOURCE_DATE_EPOCH"), Epoch{});
}

std::string thrust_law(const ThrustConfig& thrust) {
  if (thrust.terms.empty()) return "none";
  std::string law = "R12 =";
  char buffer[96];
  for (std::size_t k = 0; k < thrust.terms.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%s %.17g Delta^%.17g", k == 0 ? "" : " +", thrust.terms[k].coefficient,
                  thrust.terms[k].power);
    law += buffer;
  }
  law += thrust.coupling == ThrustCoupling::pairwise ? ", pairwise coupling" : ", mean-direction coupling";
  std::snprintf(buffer, sizeof buffer, ", direction noise %.17g, seed %llu", thrust.direction_noise,
                static_cast<unsigned long long>(thrust.seed));
  law += buffer;
  if (!thrust.has_thruster.empty()) {
    law += ", thrusters on";
    for (std::size_t k = 0; k < thrust.has_thruster.size(); ++k)
      if (thrust.has_thruster[k]) law += " SAT" + std::to_string(k + 1);
  }
  return law;
}

std::vector<std::string> trajectory_comments(const std::string& title, const std::string& model,
                                             const std::string& thrust_law) {
  std::vector<std::string> lines;
  wrap(lines, "title:", title);
  wrap(lines, "model:", model);
  wrap(lines, "thrust law:", thrust_law);
  lines.push_back("written by formflight " FORMFLIGHT_VERSION);
  return lines;
}

std::vector<std::filesystem::path> write_trajectory_files(const Trajectory& trajectory,
                                                          const TrajectoryOutputOptions& o,
                                                          const std::vector<std::string>& comments,
                                                          const std::string& title,
                                                          const std::filesystem::path& keep_dir) {
  std::vector<std::filesystem::path> written;
  OemExportOptions oem;
  oem.creation_date = creation_date(std::getenv("SOURCE_DATE_EPOCH"), trajectory.epoch);
  oem.comments = comments;
  // The exact epoch (t = 0), which export needs to rebuild the run's times from the kept file.
  oem.comments.push_back(std::string(kEpochCommentPrefix) + format_epoch(trajectory.epoch, 9) + " TT");
  if (o.keep) {
    const auto path = keep_dir / kKeptTrajectoryName;
    write_file_atomically(path, oem::write_kvn(trajectory_oem(trajectory, oem)));
    written.push_back(path);
  }
  if (!o.oem_path.empty()) {
    oem.frame = oem_frame_named(o.oem_frame);
    oem.version = o.oem_version;
    write_file_atomically(o.oem_path, oem::write_kvn(trajectory_oem(trajectory, oem)));
    written.emplace_back(o.oem_path);
  }
  if (!o.czml_path.empty()) {
    CzmlOptions czml;
    czml.title = title;
    czml.error_km = o.czml_error_km;
    write_file_atomically(o.czml_path, write_czml(trajectory, czml));
    written.emplace_back(o.czml_path);
  }
  return written;
}

}  // namespace ff
