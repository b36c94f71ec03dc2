#include "app/run/trajectory_recorder.hpp"

#include <cstdlib>
#include <stdexcept>

#include "app/interchange/czml_writer.hpp"
#include "app/interchange/oem_writer.hpp"
#include "app/io/atomic_file.hpp"
#include "sim/ephemeris/epoch.hpp"

namespace ff {

namespace {

// Samples a batch carries to the worker: large enough that the hand-over is rare (about 80 times
// in 1e5 tu at 0.5 tu), small enough that the worker starts early and the last batch is quick.
constexpr std::size_t kBatchSamples = 2500;

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(const TrajectoryOutputOptions& options, const Epoch& epoch,
                                       std::size_t expected_samples, std::filesystem::path keep_dir)
    : options_(options), epoch_(epoch), expected_samples_(expected_samples) {
  creation_date_ = creation_date(std::getenv("SOURCE_DATE_EPOCH"), epoch);
  const auto frame_index = [&](OemFrame frame, const std::filesystem::path& beside) {
    for (std::size_t i = 0; i < frames_.size(); ++i)
      if (frames_[i].frame == frame) return i;
    frames_.push_back(FrameLines{frame, beside, {}, {}});
    return frames_.size() - 1;
  };
  if (options.keep) {
    OemFile kept{keep_dir / kKeptTrajectoryName, {}, 0};
    kept.frame_lines = frame_index(OemFrame::gcrf, kept.path);
    oem_files_.push_back(kept);
  }
  if (!options.oem_path.empty()) {
    OemFile asked{options.oem_path, {}, 0};
    asked.options.frame = oem_frame_named(options.oem_frame);
    asked.options.version = options.oem_version;
    asked.frame_lines = frame_index(asked.options.frame, asked.path);
    oem_files_.push_back(asked);
  }
  if (!options.czml_path.empty()) {
    czml_trajectory_.emplace();
    czml_trajectory_->epoch = epoch;
  }
  if (options.any()) worker_ = std::thread([this] { work(); });
}

TrajectoryRecorder::~TrajectoryRecorder() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    write_ = false;
  }
  wake_.notify_one();
  worker_.join();
}

void TrajectoryRecorder::add(const FormationState& state) {
  if (!worker_.joinable()) return;
  if (any_sample_ && !(state.t_tu > last_t_tu_)) return;
  if (!any_sample_) {
    satellites_ = state.size();
    batch_.t_tu.reserve(kBatchSamples);
    batch_.r.reserve(kBatchSamples * satellites_);
    batch_.v.reserve(kBatchSamples * satellites_);
  }
  any_sample_ = true;
  last_t_tu_ = state.t_tu;
  batch_.t_tu.push_back(state.t_tu);
  batch_.r.insert(batch_.r.end(), state.r.begin(), state.r.end());
  batch_.v.insert(batch_.v.end(), state.v.begin(), state.v.end());
  if (batch_.t_tu.size() >= kBatchSamples) hand_over_batch();
}

void TrajectoryRecorder::hand_over_batch() {
  if (batch_.t_tu.empty()) return;
  bool recycled = false;
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(batch_));
    if (!spare_.empty()) {
      batch_ = std::move(spare_.back());
      spare_.pop_back();
      recycled = true;
    }
  }
  wake_.notify_one();
  if (!recycled) {
    batch_ = Batch{};
    batch_.t_tu.reserve(kBatchSamples);
    batch_.r.reserve(kBatchSamples * satellites_);
    batch_.v.reserve(kBatchSamples * satellites_);
  }
}

void TrajectoryRecorder::work() {
  for (;;) {
    Batch batch;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty() || (closing_ && !write_)) break;
      batch = std::move(queue_.front());
      queue_.pop_front();
    }
    bool failed = false;
    {
      std::lock_guard lock(mutex_);
      failed = failure_ != nullptr;  // then drain, so that the run is not held up by a failed file
    }
    if (!failed) {
      try {
        format(batch);
      } catch (...) {
        std::lock_guard lock(mutex_);
        failure_ = std::current_exception();
      }
    }
    batch.t_tu.clear();
    batch.r.clear();
    batch.v.clear();
    std::lock_guard lock(mutex_);
    spare_.push_back(std::move(batch));
  }
  bool write = false;
  {
    std::lock_guard lock(mutex_);
    all_taken_ = true;
    write = write_ && !failure_;
  }
  drained_.notify_all();
  if (!write) return;
  // From here on finish reads only the CZML's trajectory, and the worker holds no lock while it
  // writes (comments_ is not touched again until the join).
  try {
    for (const OemFile& file : oem_files_) write_oem(file);
  } catch (...) {
    std::lock_guard lock(mutex_);
    failure_ = std::current_exception();
  }
}

void TrajectoryRecorder::format(const Batch& batch) {
  const std::size_t n = satellites_;
  if (czml_trajectory_) {
    Trajectory& tr = *czml_trajectory_;
    if (tr.t_tu.empty()) {
      tr.satellites = n;
      tr.t_tu.reserve(expected_samples_);
      tr.r.reserve(expected_samples_ * n);
      tr.v.reserve(expected_samples_ * n);
    }
    tr.t_tu.insert(tr.t_tu.end(), batch.t_tu.begin(), batch.t_tu.end());
    tr.r.insert(tr.r.end(), batch.r.begin(), batch.r.end());
    tr.v.insert(tr.v.end(), batch.v.begin(), batch.v.end());
  }
  for (FrameLines& frame : frames_) {
    if (frame.samples.empty()) {
      frame.samples.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        frame.samples[k].reserve(expected_samples_);
        std::filesystem::path spill = frame.spill_beside;
        spill += '.';
        spill += satellite_object_name(k);
        frame.lines.push_back(std::make_unique<SpillFile>(frame.spill_beside, spill));
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<oem::Sample>& samples = frame.samples[k];
      line_buffer_.clear();
      for (std::size_t i = 0; i < batch.t_tu.size(); ++i) {
        samples.push_back(
            trajectory_sample(frame.frame, epoch_, batch.t_tu[i], batch.r[i * n + k], batch.v[i * n + k]));
        oem::append_sample_line(line_buffer_, samples.back(), TimeScale::tt);
      }
      frame.lines[k]->write(line_buffer_);
    }
  }
}

// As write_trajectory_files writes it: the message without samples, each segment completed from
// the frame's samples (moved in and back, since two files may share them), then the header, each
// segment's metadata and its spilled lines.
void TrajectoryRecorder::write_oem(const OemFile& file) {
  FrameLines& frame = frames_[file.frame_lines];
  if (frame.samples.empty()) throw std::invalid_argument("the run kept no trajectory samples");
  OemExportOptions options = file.options;
  options.creation_date = creation_date_;
  options.comments = comments_;
  oem::Message m = trajectory_oem_without_samples(satellites_, options);
  for (std::size_t k = 0; k < satellites_; ++k) {
    m.segments[k].samples.swap(frame.samples[k]);
    finish_trajectory_segment(m.segments[k]);
  }
  AtomicFile out(file.path);
  out.write(oem::kvn_header(m));
  for (std::size_t k = 0; k < satellites_; ++k) {
    out.write(oem::kvn_segment_meta(m.segments[k]));
    out.append_copy(*frame.lines[k]);
  }
  for (std::size_t k = 0; k < satellites_; ++k) m.segments[k].samples.swap(frame.samples[k]);
  out.commit();
}

std::vector<std::filesystem::path> TrajectoryRecorder::finish(const std::vector<std::string>& comments,
                                                              const std::string& title) {
  std::vector<std::string> oem_comments = comments;
  // The exact epoch (t = 0), which export needs to rebuild the run's times from the kept file.
  oem_comments.push_back(std::string(kEpochCommentPrefix) + format_epoch(epoch_, 9) + " TT");
  if (worker_.joinable()) {
    hand_over_batch();
    std::unique_lock lock(mutex_);
    comments_ = std::move(oem_comments);
    closing_ = true;
    write_ = true;
    wake_.notify_one();
    drained_.wait(lock, [&] { return all_taken_; });
  }
  // The CZML is made and synced beside the worker's OEMs, and appears only once they have.
  std::optional<AtomicFile> czml_file;
  std::exception_ptr czml_failure;
  if (czml_trajectory_) {
    try {
      const std::string czml = write_czml(*czml_trajectory_, CzmlOptions{title, options_.czml_error_km});
      czml_file.emplace(options_.czml_path);
      czml_file->write(czml);
      czml_file->sync();
    } catch (...) {
      czml_failure = std::current_exception();
    }
  }
  if (worker_.joinable()) worker_.join();
  frames_.clear();  // the spill files and the samples
  if (failure_) std::rethrow_exception(failure_);
  if (czml_failure) std::rethrow_exception(czml_failure);
  std::vector<std::filesystem::path> written;
  for (const OemFile& file : oem_files_) written.push_back(file.path);
  if (czml_file) {
    czml_file->commit();
    written.emplace_back(options_.czml_path);
  }
  return written;
}

}  // namespace ff
