#pragma once
// An output file that grows over a long command and survives being killed: it is written under
// a fixed temporary name (FINAL.partial) in the final folder, made durable at each checkpoint
// (sync: flush + fsync, returning the length that the checkpoint records), and renamed onto the
// final name by commit. On --resume, open_resumed truncates the partial file to the length of the
// checkpoint, so that rows written after it (and lost to the kill) are written again, identically.
// Every write, flush, fsync, truncate, close and rename is checked and throws IoError; the final
// name holds a complete file or the previous one, never a part.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string_view>

namespace ff {

class ResumableFile {
 public:
  // Starts an empty partial file (replacing a stale one).
  static ResumableFile create(const std::filesystem::path& final_path);
  // Reopens FINAL.partial, truncated to `length_bytes`; IoError when it is missing or shorter.
  static ResumableFile open_resumed(const std::filesystem::path& final_path, std::uint64_t length_bytes);
  static std::filesystem::path partial_path(const std::filesystem::path& final_path);

  ResumableFile(ResumableFile&& other) noexcept;
  ResumableFile& operator=(ResumableFile&&) = delete;
  ResumableFile(const ResumableFile&) = delete;
  ~ResumableFile();  // closes; the partial file stays for a later --resume

  void write(std::string_view bytes);
  // Flushes and fsyncs; returns the file's length in bytes.
  std::uint64_t sync();
  // sync, close, rename onto the final name, fsync the folder.
  void commit();

 private:
  ResumableFile(std::filesystem::path final_path, std::FILE* file, std::uint64_t length);
  [[noreturn]] void fail(const std::string& what);
  std::filesystem::path final_path_;
  std::FILE* file_ = nullptr;
  std::uint64_t length_ = 0;
};

// fsync of a folder (after a rename in it); errors are reported as IoError.
void sync_directory(const std::filesystem::path& folder);

}  // namespace ff
