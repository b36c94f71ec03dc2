#include "app/sweep/sweep_manifest.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/io/atomic_file.hpp"
#include "app/io/json_writer.hpp"
#include "app/io/version.hpp"

namespace ff::sweep {

namespace {

// The one-line JSON of the writer (JsonWriter indents; a manifest line must be one line).
std::string one_line(const std::string& json) {
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < json.size()) out += json[++i];
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
      out += c;
    } else if (c != '\n' && c != ' ') {
      out += c;
    }
  }
  return out + "\n";
}

// The string or number value of "key" in a line this file wrote ("" when absent).
std::string field(const std::string& line, const std::string& key) {
  const std::string needle = "\"" + key + "\":";
  const std::size_t at = line.find(needle);
  if (at == std::string::npos) return "";
  std::size_t i = at + needle.size();
  if (i < line.size() && line[i] == '"') {
    std::string value;
    for (++i; i < line.size() && line[i] != '"'; ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) ++i;
      value += line[i];
    }
    return value;
  }
  const std::size_t end = line.find_first_of(",}", i);
  return line.substr(i, end == std::string::npos ? std::string::npos : end - i);
}

void append_locked(const std::filesystem::path& file, const std::string& line, bool truncate) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (truncate ? O_TRUNC : O_APPEND), 0644);
  if (fd < 0) throw IoError("cannot open " + file.string() + ": " + std::strerror(errno));
  bool ok = ::flock(fd, LOCK_EX) == 0;
  std::size_t written = 0;
  while (ok && written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) written += static_cast<std::size_t>(n);
  }
  ok = ok && ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!ok) throw IoError("cannot write " + file.string() + ": " + std::strerror(saved));
}

}  // namespace

std::string binary_version() { return kFormflightVersion; }

void write_manifest_header(const std::filesystem::path& file, const ManifestHeader& h) {
  JsonWriter json;
  json.begin_object()
      .value("manifest", "formflight sweep")
      .value("sweep_file", h.sweep_file)
      .value("sweep_hash", h.sweep_hash)
      .value("base_hash", h.base_hash)
      .value("plan_hash", h.plan_hash)
      .value("binary_version", h.binary_version)
      .value("runs_total", h.runs_total)
      .value("chunk_size", h.chunk_size)
      .end_object();
  append_locked(file, one_line(json.str()), true);
}

void append_manifest_entry(const std::filesystem::path& file, const ManifestEntry& e) {
  JsonWriter json;
  json.begin_object()
      .value("index", e.index)
      .value("status", e.status)
      .value("scenario_hash", e.scenario_hash)
      .end_object();
  append_locked(file, one_line(json.str()), false);
}

Manifest read_manifest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read " + file.string() + " (not a campaign folder?)");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  Manifest m;
  std::size_t start = 0;
  bool first = true;
  while (start < all.size()) {
    const std::size_t end = all.find('\n', start);
    if (end == std::string::npos) break;  // cut short by a kill: not a line
    const std::string line = all.substr(start, end - start);
    start = end + 1;
    if (first) {
      if (field(line, "manifest") != "formflight sweep") throw IoError(file.string() + ":1: not a sweep manifest");
      m.header.sweep_file = field(line, "sweep_file");
      m.header.sweep_hash = field(line, "sweep_hash");
      m.header.base_hash = field(line, "base_hash");
      m.header.plan_hash = field(line, "plan_hash");
      m.header.binary_version = field(line, "binary_version");
      m.header.runs_total = std::atoll(field(line, "runs_total").c_str());
      m.header.chunk_size = std::atoll(field(line, "chunk_size").c_str());
      first = false;
      continue;
    }
    const std::string index = field(line, "index");
    if (index.empty()) continue;
    ManifestEntry e{std::atoll(index.c_str()), field(line, "status"), field(line, "scenario_hash")};
    m.entries[e.index] = e;
  }
  if (first) throw IoError(file.string() + ": no manifest header");
  return m;
}

}  // namespace ff::sweep
