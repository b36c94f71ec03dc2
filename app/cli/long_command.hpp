#pragma once
// The shape that every long command shares (`formflight run`, `render`, `replay`, `paper`),
// written once (docs/RELIABILITY.md):
//   - one output folder, named by --out DIR or by --resume DIR (the same folder when both are given);
//   - outputs that exist are refused unless --force, or continued with --resume;
//   - SIGINT or SIGTERM writes a checkpoint and exits 128 + the signal, naming the resume command;
//   - the exception-to-exit-code ladder: bad input exits 2 (a SourceError's message, which carries
//     its own FILE:LINE:COL, as it is), an I/O failure 1 naming the checkpoint it kept, anything
//     else 1 (app/io/exit_codes.hpp).
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "app/io/exit_codes.hpp"
#include "sim/source_error.hpp"

namespace ff {

class LongCommand {
 public:
  explicit LongCommand(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }

  // "formflight NAME: MESSAGE" on stderr; return kExitBadInput and kExitFailure.
  int bad_input(const std::string& message) const;
  int failure(const std::string& message) const;

  // The folder of --out and --resume. Throws std::invalid_argument when they name different
  // folders, or with the message `missing` when neither is given.
  std::string output_folder(const std::string& out, const std::string& resume, const std::string& missing) const;

  // The outputs-exist rule: "PATH: output exists (HINT)" on stderr; returns kExitBadInput.
  int outputs_exist(const std::filesystem::path& path, const std::string& hint = "use --force to overwrite") const;

  // "formflight NAME: interrupted STATE; continue with: formflight NAME --resume DIR", where STATE
  // says what was kept (" at t = 1.5 tu; checkpoint written"); returns 128 + signal.
  int interrupted(int signal, const std::string& state, const std::filesystem::path& dir) const;

  // An I/O failure: "formflight NAME: WHAT", plus " (the last checkpoint is kept: formflight NAME
  // --resume DIR)" when one is; returns kExitFailure.
  int io_failure(const std::string& what, bool checkpoint_kept, const std::filesystem::path& dir) const;

  // The input phase: runs body (which returns an exit code); an AsIs error (one whose message
  // names its FILE:LINE:COL) is printed as it is, any other exception as "CONTEXT: what" (CONTEXT
  // defaults to "formflight NAME"), both exit 2.
  template <class AsIs = SourceError, class Body>
  int read_inputs(Body&& body, const std::string& context = {}) const {
    try {
      return std::forward<Body>(body)();
    } catch (const AsIs& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", context.empty() ? ("formflight " + name_).c_str() : context.c_str(), e.what());
      return kExitBadInput;
    }
  }

 private:
  std::string name_;
};

}  // namespace ff
