// The ICGEM gravity-field reader (sim/gravity/gravity_field.cpp): every input is either refused with a
// GfcError (FILE:LINE:COL: message) or read into a field with all coefficients finite. The reader
// takes a path, so the bytes go into an anonymous in-memory file (memfd).
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "fuzz/fuzz_target.hpp"
#include "sim/gravity/gravity_field.hpp"

FORMFLIGHT_FUZZ_TARGET(gfc) {
  const int fd = ::memfd_create("fuzz.gfc", 0);
  if (fd < 0) std::abort();
  for (std::size_t done = 0; done < input.size();) {
    const ssize_t n = ::write(fd, input.data() + done, input.size() - done);
    if (n <= 0) std::abort();
    done += static_cast<std::size_t>(n);
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  try {
    const ff::GravityField field = ff::read_gfc(path);
    for (std::size_t k = 0; k < field.c.size(); ++k)
      if (!std::isfinite(field.c[k]) || !std::isfinite(field.s[k])) std::abort();
    if (field.max_degree >= 2) ff::read_gfc(path, 2);
  } catch (const ff::GfcError&) {
  }
  ::close(fd);
}
