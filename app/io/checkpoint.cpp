#include "app/io/checkpoint.hpp"

#include <fstream>
#include <iterator>
#include <span>
#include <string_view>

#include "app/io/atomic_file.hpp"
#include "app/io/state_hash.hpp"
#include "sim/state_stream.hpp"

namespace ff {

namespace {

constexpr std::string_view kMagic = "FFCKPT1\n";
constexpr std::uint64_t kByteOrder = 0x0102030405060708ull;

std::uint64_t hash_bytes(std::uint64_t h, std::string_view bytes) {
  return fnv1a64(h, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

std::string read_all(const std::filesystem::path& file, bool& ok) {
  std::ifstream in(file, std::ios::binary);
  ok = static_cast<bool>(in);
  if (!ok) return {};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ok = !in.bad();
  return bytes;
}

}  // namespace

std::uint64_t checkpoint_input_hash(const std::vector<std::filesystem::path>& files) {
  std::uint64_t h = kFnvOffsetBasis;
  for (const auto& file : files) {
    bool ok = false;
    const std::string bytes = read_all(file, ok);
    if (!ok) throw IoError("cannot read " + file.string());
    const std::uint64_t size = bytes.size();
    h = hash_bytes(h, std::string_view(reinterpret_cast<const char*>(&size), sizeof size));
    h = hash_bytes(h, bytes);
  }
  return h;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint) {
  StateWriter out;
  out.u64(kCheckpointVersion);
  out.u64(kByteOrder);
  out.text(checkpoint.command);
  out.u64(checkpoint.input_hash);
  out.text(checkpoint.input_path.string());
  out.u64(checkpoint.payload.size());
  AtomicFile f(file);
  f.write(kMagic);
  f.write(out.bytes());
  f.write(checkpoint.payload);
  StateWriter trailer;
  trailer.u64(hash_bytes(kFnvOffsetBasis, checkpoint.payload));
  f.write(trailer.bytes());
  f.commit();
}

Checkpoint read_checkpoint(const std::filesystem::path& file, const std::string& command) {
  bool ok = false;
  const std::string bytes = read_all(file, ok);
  const std::string where = file.string() + ": ";
  if (!ok) throw CheckpointError(where + "no checkpoint here (cannot read it)");
  if (bytes.compare(0, kMagic.size(), kMagic) != 0) throw CheckpointError(where + "not a formflight checkpoint");
  Checkpoint c;
  try {
    StateReader in(std::string_view(bytes).substr(kMagic.size()));
    const std::uint64_t version = in.u64();
    if (version != kCheckpointVersion)
      throw CheckpointError(where + "checkpoint version " + std::to_string(version) +
                            ", this formflight reads version " + std::to_string(kCheckpointVersion));
    if (in.u64() != kByteOrder) throw CheckpointError(where + "checkpoint written on a machine of another byte order");
    c.command = in.text();
    if (c.command != command)
      throw CheckpointError(where + "checkpoint of 'formflight " + c.command + "', not of '" + command + "'");
    c.input_hash = in.u64();
    c.input_path = in.text();
    const std::uint64_t n = in.u64();
    if (n + sizeof(std::uint64_t) != in.remaining()) throw CheckpointError(where + "checkpoint truncated or damaged");
    const std::size_t at = bytes.size() - in.remaining();
    c.payload = bytes.substr(at, n);
    StateReader trailer(std::string_view(bytes).substr(at + n));
    if (trailer.u64() != hash_bytes(kFnvOffsetBasis, c.payload))
      throw CheckpointError(where + "checkpoint damaged (hash mismatch)");
  } catch (const StateFormatError& e) {
    throw CheckpointError(where + e.what());
  }
  return c;
}

void require_same_inputs(const Checkpoint& checkpoint, std::uint64_t input_hash, const std::filesystem::path& file) {
  if (checkpoint.input_hash != input_hash)
    throw CheckpointError(file.string() +
                          ": the scenario (or a file it reads) changed since the checkpoint was written; "
                          "cannot resume (start again without --resume)");
}

}  // namespace ff
