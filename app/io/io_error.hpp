#pragma once
// A failure to read or write a file (full disk, permissions, a missing folder): exit 1 in every
// command, where bad input is exit 2 (app/io/exit_codes.hpp).
#include <stdexcept>

namespace ff {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ff
