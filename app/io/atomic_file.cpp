#include "app/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace ff {

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  temp_path_ = final_path_;
  temp_path_ += ".tmp-" + std::to_string(::getpid());
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) throw IoError("cannot write " + final_path_.string() + ": " + errno_text());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (file_) std::fclose(file_);
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
}

void AtomicFile::fail(const std::string& what) {
  const std::string message = "cannot write " + final_path_.string() + ": " + what;
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
  throw IoError(message);
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) fail("file already closed");
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail(errno_text());
}

void AtomicFile::append_copy(const SpillFile& spill) {
  if (!file_) fail("file already closed");
  if (std::fflush(file_) != 0) fail(errno_text());
  const int out = ::fileno(file_);
  off_t from = 0;
  const auto total = static_cast<off_t>(spill.size_bytes());
  bool kernel_copy = true;
  std::string buffer;
  while (from < total) {
    const auto left = static_cast<std::size_t>(total - from);
    if (kernel_copy) {
      const ssize_t n = ::copy_file_range(spill.fd(), &from, out, nullptr, left, 0);
      if (n > 0) continue;
      if (n < 0 && errno == EINTR) continue;
      // Across file systems, or where the kernel has no copy: the same bytes through memory.
      if (n < 0 && (errno == EXDEV || errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP)) {
        kernel_copy = false;
        continue;
      }
      fail(n < 0 ? errno_text() : "the spill file ended early");
    }
    buffer.resize(std::min<std::size_t>(left, 1 << 20));
    const ssize_t got = ::pread(spill.fd(), buffer.data(), buffer.size(), from);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) fail(got < 0 ? errno_text() : "the spill file ended early");
    for (ssize_t done = 0; done < got;) {
      const ssize_t put = ::write(out, buffer.data() + done, static_cast<std::size_t>(got - done));
      if (put < 0 && errno == EINTR) continue;
      if (put <= 0) fail(put < 0 ? errno_text() : "short write");
      done += put;
    }
    from += got;
  }
}

void AtomicFile::sync() {
  if (!file_) fail("file already closed");
  if (std::fflush(file_) != 0) fail(errno_text());
  if (::fsync(::fileno(file_)) != 0) fail(errno_text());
}

void AtomicFile::commit() {
  if (!file_) fail("file already closed");
  if (std::fflush(file_) != 0) fail(errno_text());
  if (::fsync(::fileno(file_)) != 0) fail(errno_text());
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail(errno_text());
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) fail(errno_text());
  committed_ = true;
  // Make the rename itself durable.
  const auto folder = final_path_.has_parent_path() ? final_path_.parent_path() : std::filesystem::path(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

}  // namespace ff
