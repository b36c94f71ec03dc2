#pragma once
// A temporary file that a writer appends to while the data is being made, and that is copied into
// the final file at the end (AtomicFile::append_copy): the bytes reach the page cache as they are
// made, and the final copy is the kernel's (copy_file_range), not a second pass through memory.
// It lives beside the final file (same file system), under TEMP_NAME.tmp-PID, and is removed by
// the destructor. Every write throws IoError naming the final file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ff {

class SpillFile {
 public:
  // final_path names the file the bytes are for (for messages); temp_path is created.
  SpillFile(std::filesystem::path final_path, std::filesystem::path temp_path);
  ~SpillFile();
  SpillFile(const SpillFile&) = delete;
  SpillFile& operator=(const SpillFile&) = delete;

  void write(std::string_view bytes);
  int fd() const { return fd_; }
  std::uint64_t size_bytes() const { return size_bytes_; }

 private:
  std::filesystem::path final_path_, temp_path_;
  int fd_ = -1;
  std::uint64_t size_bytes_ = 0;
};

}  // namespace ff
