#pragma once
// Exact serialization of a running computation (checkpoints): values are stored as their bytes,
// so a double comes back bit for bit (NaN payloads and signed zeros included) and a restored
// integrator continues exactly like the one that was saved. The layout is that of the host
// (byte order, IEEE 754 doubles): a checkpoint is read back on the machine type that wrote it,
// and the file header records the byte order (app/io/checkpoint.hpp). No I/O here: the
// writer fills a byte string, the reader checks every read against the end of its bytes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/formation_state.hpp"
#include "sim/vec3.hpp"

namespace ff {

// A checkpoint that is truncated, of another layout, or inconsistent with the set-up it is
// loaded into.
class StateFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  void u64(std::uint64_t x) { raw(&x, sizeof x); }
  void i64(std::int64_t x) { raw(&x, sizeof x); }
  void f64(double x) { raw(&x, sizeof x); }
  void flag(bool x) { u64(x ? 1 : 0); }
  // A section name, checked on reading: a reader that has lost its place fails at once.
  void tag(std::string_view name) {
    u64(name.size());
    bytes_.append(name);
  }
  void text(std::string_view s) { tag(s); }
  void vectors(const std::vector<Vec3>& values) {
    u64(values.size());
    for (const Vec3& x : values)
      for (int d = 0; d < 3; ++d) f64(x[d]);
  }
  void doubles(const std::vector<double>& values) {
    u64(values.size());
    for (double x : values) f64(x);
  }
  void state(const FormationState& s) {
    f64(s.t_tu);
    vectors(s.r);
    vectors(s.v);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}

  std::uint64_t u64() { return value<std::uint64_t>(); }
  std::int64_t i64() { return value<std::int64_t>(); }
  double f64() { return value<double>(); }
  bool flag() {
    const std::uint64_t x = u64();
    if (x > 1) throw StateFormatError("checkpoint: bad flag value");
    return x == 1;
  }
  void tag(std::string_view expected) {
    const std::uint64_t n = u64();
    if (n != expected.size() || remaining() < n || bytes_.substr(at_, n) != expected)
      throw StateFormatError("checkpoint: expected section '" + std::string(expected) + "'");
    at_ += n;
  }
  std::string text() {
    const std::uint64_t n = u64();
    if (n > remaining()) throw StateFormatError("checkpoint: truncated");
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  // Reads a vector list; `expected_size` guards against a checkpoint of another formation.
  void vectors(std::vector<Vec3>& out, std::size_t expected_size) {
    const std::uint64_t n = u64();
    if (n != expected_size) throw StateFormatError("checkpoint: wrong number of satellites");
    out.resize(n);
    for (Vec3& x : out)
      for (int d = 0; d < 3; ++d) x[d] = f64();
  }
  // Reads a list of doubles of any length up to what the remaining bytes can hold.
  void doubles(std::vector<double>& out) {
    const std::uint64_t n = u64();
    if (n > remaining() / sizeof(double)) throw StateFormatError("checkpoint: truncated");
    out.resize(n);
    for (double& x : out) x = f64();
  }
  void state(FormationState& s, std::size_t satellites) {
    s.t_tu = f64();
    vectors(s.r, satellites);
    vectors(s.v, satellites);
  }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  template <typename T>
  T value() {
    if (remaining() < sizeof(T)) throw StateFormatError("checkpoint: truncated");
    T x;
    std::memcpy(&x, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return x;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace ff
