#pragma once
// The process exit codes of every formflight command (docs/OUTPUTS.md): 0 success, 1 other
// failure (I/O), 2 bad input, 3 a run stopped on a physical event, 4 `run --check` found the
// answer not converged; a command interrupted by a signal exits 128 + the signal's number.
namespace ff {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitPhysicalEvent = 3;
inline constexpr int kExitNotConverged = 4;  // run --check: the reruns moved beyond the stated bounds

}  // namespace ff
