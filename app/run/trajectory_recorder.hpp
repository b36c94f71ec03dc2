#pragma once
// The trajectory files of `formflight run` (trajectory_output.hpp), made as the run goes: the
// OEMs' data lines (the bulk of the bytes: 56 MB for 1e5 tu of two satellites at 0.5 tu) are
// formatted on a worker thread while the run integrates and appended to a spill file per
// satellite (app/io/spill_file.hpp), so that a cheap model does not wait for them at the end. The
// worker also keeps the trajectory that the CZML needs, so that the run's thread only copies each
// state into a recycled batch (no allocation, no page faults: a J2 run is slowed by either). At
// the end the worker writes each OEM (its header and metadata, which need the last sample, and the
// spill files copied in by the kernel) while the CZML (which needs the whole trajectory to choose
// its downsampling) is made on the calling thread. The files are byte for byte those of
// write_trajectory_files for the same states.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/interchange/oem_message.hpp"
#include "app/interchange/trajectory.hpp"
#include "app/interchange/trajectory_oem.hpp"
#include "app/io/spill_file.hpp"
#include "app/run/trajectory_output.hpp"
#include "sim/formation_state.hpp"

namespace ff {

class TrajectoryRecorder {
 public:
  // expected_samples reserves the CZML's trajectory; keep_dir is the run's folder, for --keep-trajectory.
  // Throws std::invalid_argument for a bad SOURCE_DATE_EPOCH.
  TrajectoryRecorder(const TrajectoryOutputOptions& options, const Epoch& epoch, std::size_t expected_samples,
                     std::filesystem::path keep_dir);
  // Without finish, stops the worker and writes nothing.
  ~TrajectoryRecorder();
  TrajectoryRecorder(const TrajectoryRecorder&) = delete;
  TrajectoryRecorder& operator=(const TrajectoryRecorder&) = delete;

  // Takes a state; one not after the last is dropped (as Trajectory::add does).
  void add(const FormationState& state);

  // Writes the files asked for, each atomically: the kept OEM, the --oem file, then the CZML (only
  // once both OEMs are written). Returns their paths. Throws IoError, or std::invalid_argument for
  // a trajectory the files cannot hold (no samples, an epoch outside the years 0000..9999).
  std::vector<std::filesystem::path> finish(const std::vector<std::string>& comments, const std::string& title);

 private:
  struct Batch {
    std::vector<double> t_tu;
    std::vector<Vec3> r, v;  // [sample * satellites + k]
  };
  // The samples and formatted data lines of one frame, per satellite (an OEM kept in GCRF and one
  // asked for in GCRF share them); the lines spill beside the first file that uses them.
  struct FrameLines {
    OemFrame frame = OemFrame::gcrf;
    std::filesystem::path spill_beside;
    std::vector<std::vector<oem::Sample>> samples;
    std::vector<std::unique_ptr<SpillFile>> lines;
  };
  struct OemFile {
    std::filesystem::path path;
    OemExportOptions options;
    std::size_t frame_lines = 0;  // index into frames_
  };

  void hand_over_batch();
  void work();
  void format(const Batch& batch);
  void write_oem(const OemFile& file);

  TrajectoryOutputOptions options_;
  Epoch epoch_;
  std::size_t expected_samples_ = 0;
  std::size_t satellites_ = 0;
  double last_t_tu_ = 0.0;
  bool any_sample_ = false;
  std::optional<Trajectory> czml_trajectory_;  // the worker's, until all_taken_
  Batch batch_;
  std::string line_buffer_;  // the worker's

  std::vector<FrameLines> frames_;  // touched by the worker only, until it is joined
  std::vector<OemFile> oem_files_;
  std::string creation_date_;

  std::mutex mutex_;
  std::condition_variable wake_;     // the worker: a batch, or closing
  std::condition_variable drained_;  // finish: the worker has taken every batch
  std::deque<Batch> queue_;
  std::vector<Batch> spare_;  // batches the worker is done with, for add to fill again
  bool closing_ = false;
  bool write_ = false;
  bool all_taken_ = false;
  std::vector<std::string> comments_;  // set with write_
  std::exception_ptr failure_;         // the worker's, rethrown by finish
  std::thread worker_;
};

}  // namespace ff
