#pragma once
// An output file that appears under its final name only when complete: it is written to a
// temporary name in the same folder, flushed, fsynced and renamed by commit(). Every write,
// flush and close is checked; a failure throws IoError and the temporary file is removed,
// so a previous file of the same name stays intact.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/io/io_error.hpp"
#include "app/io/spill_file.hpp"

namespace ff {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  // Appends a spill file's bytes, copied by the kernel where the file system can.
  void append_copy(const SpillFile& spill);
  // Flushes and fsyncs without renaming: the slow part of commit, for a writer that must wait for
  // other files before this one may appear.
  void sync();
  // Flushes, fsyncs, closes and renames onto the final path (then fsyncs the folder).
  void commit();
  const std::filesystem::path& path() const { return final_path_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::filesystem::path final_path_, temp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes a whole file atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace ff
