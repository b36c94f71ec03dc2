#pragma once
// Child processes (benchmarks, campaign engines): run a program and measure it from
// the parent, with wait4's resource usage (CPU time and peak resident memory of the child alone).
#include <string>
#include <vector>

namespace ff {

struct ChildRun {
  bool ok = false;           // started, exited normally with status 0
  double wall_s = 0.0;       // from fork to exit, seconds
  double cpu_s = 0.0;        // user + system time of the child, seconds
  double peak_rss_mb = 0.0;  // the child's ru_maxrss (VmHWM), MiB
  std::string stdout_text;   // everything the child wrote on stdout
};

// Runs argv[0] (searched in PATH) with the arguments argv[1..]; stdin is /dev/null, stderr is
// inherited. Never throws for a failing child (ok = false).
ChildRun run_child(const std::vector<std::string>& argv);

// Time (seconds) from fork to the first complete line the child writes on stderr, or a negative
// value if it ends without one. The child is then stopped (SIGTERM, then reaped).
double seconds_to_first_stderr_line(const std::vector<std::string>& argv);

// This process's CPU time (user + system) so far, seconds.
double process_cpu_seconds();

// The path of the running executable's folder (from /proc/self/exe).
std::string executable_folder();

}  // namespace ff
