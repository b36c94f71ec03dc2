#include "app/io/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>

namespace ff {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<char*> c_arguments(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  return args;
}

// In the child after fork: stdin from /dev/null, `out_fd` (if >= 0) as file descriptor `target`.
[[noreturn]] void exec_child(std::vector<char*>& args, int out_fd, int target) {
  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
  if (out_fd >= 0) dup2(out_fd, target);
  execvp(args[0], args.data());
  _exit(127);
}

}  // namespace

ChildRun run_child(const std::vector<std::string>& argv) {
  ChildRun run;
  auto args = c_arguments(argv);
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return run;
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return run;
  if (pid == 0) {
    close(pipe_fd[0]);
    exec_child(args, pipe_fd[1], STDOUT_FILENO);
  }
  close(pipe_fd[1]);
  char buffer[4096];
  ssize_t got;
  while ((got = read(pipe_fd[0], buffer, sizeof buffer)) > 0)
    run.stdout_text.append(buffer, static_cast<std::size_t>(got));
  close(pipe_fd[0]);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return run;
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  run.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  run.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return run;
}

double seconds_to_first_stderr_line(const std::vector<std::string>& argv) {
  auto args = c_arguments(argv);
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return -1.0;
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1.0;
  if (pid == 0) {
    close(pipe_fd[0]);
    exec_child(args, pipe_fd[1], STDERR_FILENO);
  }
  close(pipe_fd[1]);
  double seconds = -1.0;
  char c;
  while (read(pipe_fd[0], &c, 1) == 1) {
    if (c == '\n' || c == '\r') {
      seconds = std::chrono::duration<double>(Clock::now() - start).count();
      break;
    }
  }
  kill(pid, SIGTERM);
  close(pipe_fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return seconds;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string executable_folder() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

}  // namespace ff
