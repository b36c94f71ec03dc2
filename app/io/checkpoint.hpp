#pragma once
// Checkpoint files of long commands (docs/RELIABILITY.md, "Checkpoints"). One file holds
//
//   "FFCKPT1\n"              8 bytes, magic
//   version                  u64 (kCheckpointVersion)
//   byte order marker        u64 0x0102030405060708 as the writer's host stored it
//   command                  tagged string ("run", later "render", "replay", "paper")
//   input hash               u64 FNV-1a 64 of the inputs (checkpoint_input_hash)
//   input path               tagged string (the scenario, so that --resume needs no argument)
//   payload                  u64 length, then the command's bytes (StateWriter)
//   payload hash             u64 FNV-1a 64 of the payload
//
// Writes are atomic (AtomicFile: temporary name, fsync, rename, fsync of the folder), so a kill
// at any moment leaves either the previous checkpoint or the new one, never a mixture. A command
// adopts checkpoints by serializing what it needs (Simulation::save, RunStatistics::save, its
// writers' positions) into a StateWriter and calling write_checkpoint; on --resume it calls
// read_checkpoint with its own command name and input hash and loads the payload back.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ff {

inline constexpr std::uint64_t kCheckpointVersion = 1;

// A checkpoint that cannot be used: missing, damaged, of another version, machine type or
// command, or written for other inputs. A user error (exit code 2).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  std::string command;
  std::uint64_t input_hash = 0;
  std::filesystem::path input_path;
  std::string payload;
};

// FNV-1a 64 over the bytes of each file in order, each preceded by its length, so that any change
// of a scenario (or of a gravity field file it names) changes the hash. Throws IoError when a file
// cannot be read.
std::uint64_t checkpoint_input_hash(const std::vector<std::filesystem::path>& files);

// Writes atomically. Throws IoError.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);

// Reads and checks magic, version, byte order, payload hash, and that command and input hash are
// the expected ones. Throws CheckpointError (with the file name and what is wrong).
Checkpoint read_checkpoint(const std::filesystem::path& file, const std::string& command);

// The checkpoint's input hash must be `input_hash`; else CheckpointError naming the input.
void require_same_inputs(const Checkpoint& checkpoint, std::uint64_t input_hash, const std::filesystem::path& file);

}  // namespace ff
