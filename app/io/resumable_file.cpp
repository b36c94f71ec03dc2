#include "app/io/resumable_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "app/io/atomic_file.hpp"

namespace ff {

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

std::filesystem::path ResumableFile::partial_path(const std::filesystem::path& final_path) {
  std::filesystem::path p = final_path;
  p += ".partial";
  return p;
}

ResumableFile::ResumableFile(std::filesystem::path final_path, std::FILE* file, std::uint64_t length)
    : final_path_(std::move(final_path)), file_(file), length_(length) {}

ResumableFile::ResumableFile(ResumableFile&& other) noexcept
    : final_path_(std::move(other.final_path_)), file_(std::exchange(other.file_, nullptr)), length_(other.length_) {}

ResumableFile::~ResumableFile() {
  if (file_) std::fclose(file_);
}

ResumableFile ResumableFile::create(const std::filesystem::path& final_path) {
  const auto partial = partial_path(final_path);
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (!f) throw IoError("cannot write " + partial.string() + ": " + errno_text());
  return ResumableFile(final_path, f, 0);
}

ResumableFile ResumableFile::open_resumed(const std::filesystem::path& final_path, std::uint64_t length_bytes) {
  const auto partial = partial_path(final_path);
  struct stat info {};
  if (::stat(partial.c_str(), &info) != 0) throw IoError("cannot resume " + partial.string() + ": " + errno_text());
  if (static_cast<std::uint64_t>(info.st_size) < length_bytes)
    throw IoError("cannot resume " + partial.string() + ": shorter than the checkpoint says (" +
                  std::to_string(info.st_size) + " < " + std::to_string(length_bytes) + " bytes)");
  if (::truncate(partial.c_str(), static_cast<off_t>(length_bytes)) != 0)
    throw IoError("cannot resume " + partial.string() + ": " + errno_text());
  std::FILE* f = std::fopen(partial.c_str(), "ab");
  if (!f) throw IoError("cannot resume " + partial.string() + ": " + errno_text());
  return ResumableFile(final_path, f, length_bytes);
}

void ResumableFile::fail(const std::string& what) {
  const std::string message = "cannot write " + partial_path(final_path_).string() + ": " + what;
  if (file_) std::fclose(file_);
  file_ = nullptr;
  throw IoError(message);
}

void ResumableFile::write(std::string_view bytes) {
  if (!file_) fail("file already closed");
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail(errno_text());
  length_ += bytes.size();
}

std::uint64_t ResumableFile::sync() {
  if (!file_) fail("file already closed");
  if (std::fflush(file_) != 0) fail(errno_text());
  if (::fsync(::fileno(file_)) != 0) fail(errno_text());
  return length_;
}

void ResumableFile::commit() {
  sync();
  std::FILE* f = std::exchange(file_, nullptr);
  if (std::fclose(f) != 0) fail(errno_text());
  if (std::rename(partial_path(final_path_).c_str(), final_path_.c_str()) != 0) fail(errno_text());
  sync_directory(final_path_.has_parent_path() ? final_path_.parent_path() : std::filesystem::path("."));
}

void sync_directory(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw IoError("cannot open folder " + folder.string() + ": " + errno_text());
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (rc != 0) {
    errno = saved;
    throw IoError("cannot sync folder " + folder.string() + ": " + errno_text());
  }
}

}  // namespace ff
