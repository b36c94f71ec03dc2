#pragma once
// Checkpoints of `formflight paper` (docs/PAPER.md, "Interrupting and resuming"). The unit is the
// experiment: each finished experiment's ExperimentResult (everything the figures and the report
// use, and its wall time for timings.json) is written atomically to DIR/checkpoint/ID.ffck, and
// DIR/checkpoint/paper.ffck records the run itself (--quick). Every file carries one input hash
// over the experiment list (all ExperimentSpec fields, so --quick and the spans are covered) and
// the gravity field file's bytes, so a checkpoint written for other inputs is refused.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "app/paper/paper_experiments.hpp"

namespace ff::paper {

// FNV-1a 64 over the serialized specs and the bytes of the field file `field_file`.
// Throws IoError when the field file cannot be read.
std::uint64_t paper_input_hash(const std::vector<ExperimentSpec>& specs, const std::filesystem::path& field_file);

std::filesystem::path checkpoint_folder(const std::filesystem::path& out_dir);

// DIR/checkpoint/paper.ffck: the run's options (quick). Written atomically; throws IoError.
void write_run_checkpoint(const std::filesystem::path& out_dir, bool quick, std::uint64_t input_hash);
// Reads the run's `quick`; throws CheckpointError (missing, damaged, another command or version).
bool read_run_checkpoint(const std::filesystem::path& out_dir);
// Throws CheckpointError unless paper.ffck was written for `input_hash` (which depends on quick).
void require_run_inputs(const std::filesystem::path& out_dir, std::uint64_t input_hash);

// DIR/checkpoint/ID.ffck for one finished experiment. Throws IoError.
void write_experiment_checkpoint(const std::filesystem::path& out_dir, const ExperimentResult& result,
                                 std::uint64_t input_hash);
// The saved result of `spec` if its checkpoint exists; throws CheckpointError when it exists but
// is damaged, of other inputs, or of another experiment.
std::optional<ExperimentResult> read_experiment_checkpoint(const std::filesystem::path& out_dir,
                                                           const ExperimentSpec& spec, std::uint64_t input_hash);

// Removes DIR/checkpoint (after the report is written). Throws IoError.
void remove_checkpoints(const std::filesystem::path& out_dir);

}  // namespace ff::paper
