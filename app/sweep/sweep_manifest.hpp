#pragma once
// manifest.jsonl of a campaign folder: a header line that pins what the campaign is (the sweep
// file, its hashes, the binary's version, the plan's hash), then one line per finished run,
// appended under an exclusive lock (flock) with one write and fsynced, so that any number of
// chunk processes on the same machine may append, and a killed campaign leaves a file whose
// complete lines all parse (a last line without its newline is ignored).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace ff::sweep {

struct ManifestHeader {
  std::string sweep_file;  // absolute path of the sweep file
  std::string sweep_hash, base_hash, plan_hash;
  std::string binary_version;
  long long runs_total = 0;
  long long chunk_size = 1;
};

struct ManifestEntry {
  long long index = 0;
  std::string status;
  std::string scenario_hash;
};

// The version written into manifests; a campaign refuses to resume under another.
std::string binary_version();

// Creates (truncates) the manifest with its header, fsynced. Throws IoError.
void write_manifest_header(const std::filesystem::path& file, const ManifestHeader& header);
// Appends one run's line (locked, fsynced). Throws IoError.
void append_manifest_entry(const std::filesystem::path& file, const ManifestEntry& entry);

struct Manifest {
  ManifestHeader header;
  std::map<long long, ManifestEntry> entries;  // the last line of each run wins
};
// Throws IoError when the file cannot be read or its header is not a manifest header.
Manifest read_manifest(const std::filesystem::path& file);

}  // namespace ff::sweep
