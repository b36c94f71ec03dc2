#pragma once
// A replay file as written (docs/REPLAY.md): the header and the statements in file order, each
// with its position, includes already expanded. Plain data; replay_parser.hpp reads it,
// replay_timeline.hpp resolves it against a scenario.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/overlay_input.hpp"
#include "sim/source_error.hpp"

namespace ff {

// A user error in a replay file: what() is "FILE:LINE:COL: message".
class ReplayError : public SourceError {
 public:
  using SourceError::SourceError;
};

// Where a statement (or one of its words) is written; line and column 1-based.
struct ReplayPosition {
  std::string file;  // as shown in messages (the path given, or the include's resolved path)
  int line = 0, column = 0;
  [[noreturn]] void fail(const std::string& message) const { throw ReplayError(file, line, column, message); }
};

// The header: how the output looks. Optional values fall back to the defaults in docs/REPLAY.md.
struct ReplayHeader {
  std::filesystem::path scenario;  // resolved against the replay file's folder
  std::string scenario_as_written;
  std::optional<ReplayPosition> scenario_at;
  int width_px = 1280, height_px = 720;
  int fps = 30;
  bool overlay = true;
  std::optional<double> time_per_frame_tu;  // from time-per-frame or speed
  std::optional<long long> frames;          // from frames or duration
};

// When the statements after a time stamp happen: at a frame, or at the first frame whose time
// is at or after t_tu.
struct ReplayStamp {
  std::optional<long long> frame;
  double t_tu = 0.0;
  ReplayPosition at;
};

struct ReplayStatement {
  enum class Kind {
    set,   // name value
    ramp,  // name from to over `frames`
    pause,
    resume,
    snapshot,  // text: file name
    chapter,   // text: caption
    input,     // event
    click,     // text: widget path
    drag,      // text: widget path, from/to fractions over `frames`
    applied,   // name value (recordings)
  };
  Kind kind = Kind::set;
  ReplayPosition at;
  std::string name;         // set, ramp, applied: the parameter's documented name ("thruster.2")
  std::string value;        // set, applied: the value word normalized ("off", "2e-06", "barycentre")
  double number = 0.0;      // set, applied of a numeric parameter; ramp: start; drag: start fraction
  double number_end = 0.0;  // ramp: end; drag: end fraction
  long long frames = 0;     // ramp, drag: the interval
  std::string text;         // snapshot, chapter, click, drag
  render::InputEvent event;
  // The time stamp in force (none: before the first stamp, i.e. frame 0).
  std::optional<ReplayStamp> stamp;
};

struct ReplayScript {
  std::filesystem::path file;  // the top-level replay file
  ReplayHeader header;
  std::vector<ReplayStatement> statements;
  bool is_recording() const;  // holds `applied` lines
};

}  // namespace ff
