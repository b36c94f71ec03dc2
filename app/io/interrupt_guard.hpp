#pragma once
// SIGINT and SIGTERM during a long command: the handler only records the signal; the command
// polls interrupt_signal() at its next safe point (a sample), writes a checkpoint and exits with
// 128 + the signal number, telling the user how to resume. SIGXFSZ (a file-size limit) is
// ignored while the guard lives, so that exceeding the limit makes the write fail with EFBIG and
// the command reports it like a full disk, instead of being killed with a half-written output.
#include <csignal>

namespace ff {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers (and clears a signal recorded earlier)
  ~InterruptGuard();  // restores the previous handlers
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // The signal received since construction (SIGINT or SIGTERM), or 0.
  static int interrupt_signal();

 private:
  struct sigaction old_int_ {
  }, old_term_{}, old_xfsz_{};
};

// For commands without checkpoints (render): ignore SIGXFSZ for the rest of the process, so that
// a file-size limit makes writes fail (EFBIG) and the command ends with its I/O error message.
void ignore_file_size_signal();

}  // namespace ff
