#include "app/cli/long_command.hpp"

#include <stdexcept>

namespace ff {

int LongCommand::bad_input(const std::string& message) const {
  std::fprintf(stderr, "formflight %s: %s\n", name_.c_str(), message.c_str());
  return kExitBadInput;
}

int LongCommand::failure(const std::string& message) const {
  std::fprintf(stderr, "formflight %s: %s\n", name_.c_str(), message.c_str());
  return kExitFailure;
}

std::string LongCommand::output_folder(const std::string& out, const std::string& resume,
                                       const std::string& missing) const {
  if (!resume.empty() && !out.empty() && out != resume)
    throw std::invalid_argument("--out and --resume name different folders");
  if (resume.empty() && out.empty()) throw std::invalid_argument(missing);
  return resume.empty() ? out : resume;
}

int LongCommand::outputs_exist(const std::filesystem::path& path, const std::string& hint) const {
  std::fprintf(stderr, "%s: output exists (%s)\n", path.c_str(), hint.c_str());
  return kExitBadInput;
}

int LongCommand::interrupted(int signal, const std::string& state, const std::filesystem::path& dir) const {
  std::fprintf(stderr, "formflight %s: interrupted%s; continue with: formflight %s --resume %s\n", name_.c_str(),
               state.c_str(), name_.c_str(), dir.c_str());
  return 128 + signal;
}

int LongCommand::io_failure(const std::string& what, bool checkpoint_kept, const std::filesystem::path& dir) const {
  if (checkpoint_kept) {
    std::fprintf(stderr, "formflight %s: %s (the last checkpoint is kept: formflight %s --resume %s)\n", name_.c_str(),
                 what.c_str(), name_.c_str(), dir.c_str());
  } else {
    std::fprintf(stderr, "formflight %s: %s\n", name_.c_str(), what.c_str());
  }
  return kExitFailure;
}

}  // namespace ff
