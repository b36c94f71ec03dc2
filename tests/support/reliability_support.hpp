#pragma once
// Test support for the reliability tests: start `formflight` as a child process (so that it can
// be killed at a chosen moment), wait for it, and compare output folders byte for byte.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "support/process_runner.hpp"

namespace ff::test {

// Starts FORMFLIGHT_BINARY with `args`; stdout and stderr go to `log` (appended). A non-negative
// file_size_limit_bytes sets RLIMIT_FSIZE in the child: a write beyond it fails with EFBIG (once
// SIGXFSZ is ignored, which formflight does itself), like a disk that is full.
inline pid_t spawn_formflight(const std::vector<std::string>& args, const std::filesystem::path& log,
                              long long file_size_limit_bytes = -1) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (file_size_limit_bytes >= 0) {
      const rlimit limit{static_cast<rlim_t>(file_size_limit_bytes), static_cast<rlim_t>(file_size_limit_bytes)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> argv;
    std::string binary = FORMFLIGHT_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// The exit code, or 128 + the signal that ended the child.
inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Sends `signal` after `delay`, unless the child has ended by then. Returns the exit code, and
// sets `hit` when the signal reached a running child.
inline int signal_after(pid_t pid, std::chrono::milliseconds delay, int signal, bool& hit) {
  const auto until = std::chrono::steady_clock::now() + delay;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      hit = false;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  hit = ::kill(pid, signal) == 0;
  return wait_for(pid);
}

// 'path', for a shell command line (built by appending: GCC 12 warns falsely (-Wrestrict) about
// "'" + std::string at -O2).
inline std::string quoted(const std::filesystem::path& p) {
  std::string q(1, '\'');
  q += p.string();
  q += '\'';
  return q;
}

// Sends `signal` once `ready()` holds (polled every millisecond) and `extra` more has passed,
// unless the child has ended by then. Kill points tied to the child's progress rather than to
// wall time alone stay meaningful on a loaded machine.
template <typename Ready>
int signal_when(pid_t pid, Ready ready, std::chrono::milliseconds extra, int signal, bool& hit) {
  int status = 0;
  for (;;) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      hit = false;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (ready()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return signal_after(pid, extra, signal, hit);
}

inline std::uintmax_t size_or_zero(const std::filesystem::path& file) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(file, ec);
  return ec ? 0 : n;
}

// The names of the files in a folder.
inline std::set<std::string> file_names(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) names.insert(e.path().filename().string());
  return names;
}

// summary.json without its wall_seconds line (the one field that measures the machine, not the run).
inline std::string summary_without_wall_time(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    if (line.find("\"wall_seconds\"") == std::string::npos) {
      out += line;
      out += '\n';
    }
    at = end + 1;
  }
  return out;
}

}  // namespace ff::test
