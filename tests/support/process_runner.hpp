#pragma once
// Test support: run the built `formflight` binary (FORMFLIGHT_BINARY, defined for the tests of
// tests/cli/ and tests/long/ only) and capture its exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "support/temp_files.hpp"

namespace ff::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `formflight ARGS` (ARGS is passed to the shell as written).
inline ProcessResult run_formflight(const std::string& args) {
  TempDir capture;
  const auto out = capture / "stdout", err = capture / "stderr";
  const std::string command = std::string("'") + FORMFLIGHT_BINARY + "' " + args + " >'" + out.string() + "' 2>'" +
                              err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  ProcessResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

}  // namespace ff::test
