#pragma once
// Progress of long work on stderr: a bar with ETA when stderr is a terminal, plain lines
// (every few seconds) otherwise, nothing when quiet. Only stderr: outputs are unaffected.
#include <chrono>
#include <string>

namespace ff {

class Progress {
 public:
  Progress(std::string label, double total, std::string unit, bool quiet);
  // done: amount of work done, in the same unit as total.
  void update(double done);
  void finish(const std::string& closing_text);
  // The work ended early at `done` (a run stopped by an event): the last line shows that point.
  void stop(double done, const std::string& closing_text);

 private:
  void print(double done, bool final_line);
  std::string label_, unit_;
  double total_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

// "1:02:03" or "2:03".
std::string format_duration(double seconds);

}  // namespace ff
