// Checkpoints of `formflight paper` (see paper_checkpoint.hpp).
#include "app/paper/paper_checkpoint.hpp"

#include <span>
#include <string>

#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/io/state_hash.hpp"
#include "sim/state_stream.hpp"

namespace ff::paper {
namespace {

constexpr const char* kCommand = "paper";

void save_spec(StateWriter& w, const ExperimentSpec& s) {
  w.text(s.id);
  w.text(s.title);
  w.u64(static_cast<std::uint64_t>(s.model));
  w.u64(static_cast<std::uint64_t>(s.satellites));
  w.f64(s.i_deg);
  w.f64(s.epsilon);
  w.flag(s.one_thruster);
  w.f64(s.duration_tu);
  w.f64(s.sample_tu);
  w.f64(s.fine_sample_tu);
  w.text(s.method);
  w.f64(s.tolerance);
}

// Floats go through double, which holds every float exactly.
void save_floats(StateWriter& w, const std::vector<float>& values) {
  w.u64(values.size());
  for (float x : values) w.f64(static_cast<double>(x));
}
void load_floats(StateReader& r, std::vector<float>& values) {
  std::vector<double> wide;
  r.doubles(wide);
  values.assign(wide.begin(), wide.end());
}

void save_result(StateWriter& w, const ExperimentResult& x) {
  w.tag("experiment");
  w.text(x.spec.id);
  w.text(x.integrator);
  w.text(x.forces);
  w.text(x.status);
  w.u64(x.force_evaluations);
  w.u64(x.steps);
  w.f64(x.wall_seconds);
  w.f64(x.a_km);
  w.f64(x.theta_dot0_rad_tu);
  for (const std::vector<double>* v :
       {&x.t_tu, &x.theta_rad, &x.e1, &x.e2, &x.etilde, &x.distance_km, &x.theta_avg_rad})
    w.doubles(*v);
  w.tag("pairs");
  w.u64(x.pairs.size());
  for (const PairSummary& p : x.pairs) {
    w.u64(p.k);
    for (double v : {p.theta_period_tu, p.theta_period_analytic_tu, p.theta_amplitude_rad, p.theta_mean_rad,
                     p.etilde_mean, p.etilde_min, p.etilde_max, p.distance_min_km, p.distance_max_km, p.a_mean_km})
      w.f64(v);
    w.i64(p.theta_upward_crossings);
  }
  w.tag("curves");
  w.u64(x.curves.size());
  for (const RelativeCurve& c : x.curves) {
    w.f64(c.t_centre_tu);
    w.f64(c.theta_rad);
    save_floats(w, c.x_km);
    save_floats(w, c.y_km);
    save_floats(w, c.z_km);
  }
  w.tag("snapshots");
  w.doubles(x.snapshot_t_tu);
  w.u64(x.snapshots.size());
  for (const auto& snap : x.snapshots) {
    w.u64(snap.size());
    for (const auto& p : snap)
      for (double v : p) w.f64(v);
  }
  for (double v : {x.out_of_plane_ratio, x.pair_distance_min_km, x.pair_distance_max_km, x.size_start_km, x.size_end_km,
                   x.theta_max_abs})
    w.f64(v);
  w.tag("end");
}

// A count read from a checkpoint, bounded by what the remaining bytes can hold (each element
// takes at least `min_bytes`), so that a damaged count cannot make us allocate without bound.
std::size_t bounded_count(StateReader& r, std::size_t min_bytes) {
  const std::uint64_t n = r.u64();
  if (n > r.remaining() / min_bytes) throw StateFormatError("checkpoint: truncated");
  return static_cast<std::size_t>(n);
}

ExperimentResult load_result(StateReader& r, const ExperimentSpec& spec) {
  ExperimentResult x;
  x.spec = spec;
  r.tag("experiment");
  if (r.text() != spec.id) throw StateFormatError("checkpoint: another experiment");
  x.integrator = r.text();
  x.forces = r.text();
  x.status = r.text();
  x.force_evaluations = r.u64();
  x.steps = r.u64();
  x.wall_seconds = r.f64();
  x.a_km = r.f64();
  x.theta_dot0_rad_tu = r.f64();
  for (std::vector<double>* v : {&x.t_tu, &x.theta_rad, &x.e1, &x.e2, &x.etilde, &x.distance_km, &x.theta_avg_rad})
    r.doubles(*v);
  r.tag("pairs");
  x.pairs.resize(bounded_count(r, 12 * sizeof(double)));
  for (PairSummary& p : x.pairs) {
    p.k = static_cast<std::size_t>(r.u64());
    for (double* v :
         {&p.theta_period_tu, &p.theta_period_analytic_tu, &p.theta_amplitude_rad, &p.theta_mean_rad, &p.etilde_mean,
          &p.etilde_min, &p.etilde_max, &p.distance_min_km, &p.distance_max_km, &p.a_mean_km})
      *v = r.f64();
    p.theta_upward_crossings = static_cast<int>(r.i64());
  }
  r.tag("curves");
  x.curves.resize(bounded_count(r, 5 * sizeof(double)));
  for (RelativeCurve& c : x.curves) {
    c.t_centre_tu = r.f64();
    c.theta_rad = r.f64();
    load_floats(r, c.x_km);
    load_floats(r, c.y_km);
    load_floats(r, c.z_km);
  }
  r.tag("snapshots");
  r.doubles(x.snapshot_t_tu);
  x.snapshots.resize(bounded_count(r, sizeof(double)));
  for (auto& snap : x.snapshots) {
    snap.resize(bounded_count(r, 3 * sizeof(double)));
    for (auto& p : snap)
      for (double& v : p) v = r.f64();
  }
  for (double* v : {&x.out_of_plane_ratio, &x.pair_distance_min_km, &x.pair_distance_max_km, &x.size_start_km,
                    &x.size_end_km, &x.theta_max_abs})
    *v = r.f64();
  r.tag("end");
  if (r.remaining() != 0) throw StateFormatError("checkpoint: trailing bytes");
  return x;
}

// The paper's own wording of require_same_inputs (there is no scenario file).
void require_same_paper_inputs(const Checkpoint& c, std::uint64_t input_hash, const std::filesystem::path& file) {
  if (c.input_hash != input_hash)
    throw CheckpointError(file.string() +
                          ": the experiments (--quick, their spans) or the gravity field file changed "
                          "since the checkpoint was written; cannot resume (start again without --resume)");
}

std::filesystem::path run_file(const std::filesystem::path& out_dir) {
  return checkpoint_folder(out_dir) / "paper.ffck";
}
std::filesystem::path experiment_file(const std::filesystem::path& out_dir, const std::string& id) {
  return checkpoint_folder(out_dir) / (id + ".ffck");
}

}  // namespace

std::uint64_t paper_input_hash(const std::vector<ExperimentSpec>& specs, const std::filesystem::path& field_file) {
  StateWriter w;
  w.u64(specs.size());
  for (const ExperimentSpec& s : specs) save_spec(w, s);
  w.u64(checkpoint_input_hash({field_file}));
  const std::string& bytes = w.bytes();
  return fnv1a64(kFnvOffsetBasis,
                 std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

std::filesystem::path checkpoint_folder(const std::filesystem::path& out_dir) { return out_dir / "checkpoint"; }

void write_run_checkpoint(const std::filesystem::path& out_dir, bool quick, std::uint64_t input_hash) {
  std::error_code ec;
  std::filesystem::create_directories(checkpoint_folder(out_dir), ec);
  if (ec) throw IoError("cannot create " + checkpoint_folder(out_dir).string() + ": " + ec.message());
  StateWriter w;
  w.tag("paper run");
  w.flag(quick);
  write_checkpoint(run_file(out_dir), {kCommand, input_hash, out_dir, w.bytes()});
}

bool read_run_checkpoint(const std::filesystem::path& out_dir) {
  const std::filesystem::path file = run_file(out_dir);
  const Checkpoint c = read_checkpoint(file, kCommand);
  try {
    StateReader r(c.payload);
    r.tag("paper run");
    return r.flag();
  } catch (const StateFormatError& e) {
    throw CheckpointError(file.string() + ": " + e.what());
  }
}

void require_run_inputs(const std::filesystem::path& out_dir, std::uint64_t input_hash) {
  const std::filesystem::path file = run_file(out_dir);
  require_same_paper_inputs(read_checkpoint(file, kCommand), input_hash, file);
}

void write_experiment_checkpoint(const std::filesystem::path& out_dir, const ExperimentResult& result,
                                 std::uint64_t input_hash) {
  StateWriter w;
  save_result(w, result);
  write_checkpoint(experiment_file(out_dir, result.spec.id), {kCommand, input_hash, out_dir, w.bytes()});
}

std::optional<ExperimentResult> read_experiment_checkpoint(const std::filesystem::path& out_dir,
                                                           const ExperimentSpec& spec, std::uint64_t input_hash) {
  const std::filesystem::path file = experiment_file(out_dir, spec.id);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  const Checkpoint c = read_checkpoint(file, kCommand);
  require_same_paper_inputs(c, input_hash, file);
  try {
    StateReader r(c.payload);
    return load_result(r, spec);
  } catch (const StateFormatError& e) {
    throw CheckpointError(file.string() + ": " + e.what());
  }
}

void remove_checkpoints(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::remove_all(checkpoint_folder(out_dir), ec);
  if (ec) throw IoError("cannot remove " + checkpoint_folder(out_dir).string() + ": " + ec.message());
}

}  // namespace ff::paper
