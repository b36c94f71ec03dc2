#include "app/replay/replay_parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "app/replay/replay_parameters.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

namespace fs = std::filesystem;

struct Token {
  std::string text;
  int column = 1;
  bool quoted = false;
};

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

const std::vector<std::string>& statement_names() {
  static const std::vector<std::string> names = {
      "scenario", "size",   "fps",   "overlay", "time-per-frame", "speed", "frames", "duration",
      "include",  "@frame", "@t",    "set",     "ramp",           "pause", "resume", "snapshot",
      "chapter",  "mouse",  "wheel", "key",     "text",           "click", "drag",   "applied"};
  return names;
}

// A word of the file as shown in a message: bytes outside printable ASCII as \xNN (a file of
// binary garbage must not send control codes to the terminal), at most kShownBytes of it.
constexpr std::size_t kShownBytes = 40;
std::string printable(std::string_view text, std::size_t max_bytes = std::string_view::npos) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (k == max_bytes) {
      out += "... (" + std::to_string(text.size()) + " bytes)";
      break;
    }
    const auto c = static_cast<unsigned char>(text[k]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out;
}
std::string shown(std::string_view word) { return printable(word, kShownBytes); }

bool is_header(std::string_view word) {
  return word == "scenario" || word == "size" || word == "fps" || word == "overlay" || word == "time-per-frame" ||
         word == "speed" || word == "frames" || word == "duration";
}

class Parser {
 public:
  explicit Parser(ReplayScript& script)
      : script_(script), errors_(script.file.string(), SourceErrorList::Order::as_found) {}

  void parse(std::string_view text, const std::string& name, const fs::path& base_dir, std::vector<fs::path>& stack) {
    int line_number = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_number;
      // A bad line is recorded and the next one read, so that every mistake is reported at once.
      try {
        statement(tokens(line, name, line_number), name, line_number, base_dir, stack);
      } catch (const ReplayError& e) {
        record(e);
        if (line.find("scenario") != std::string_view::npos && !script_.header.scenario_at) scenario_failed_ = true;
      }
      if (end == text.size()) break;
      start = end + 1;
    }
  }

  void include(const fs::path& file, const std::string& name, std::vector<fs::path>& stack,
               const ReplayPosition* from) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    for (const fs::path& open : stack)
      if (open == canonical) from->fail("include cycle: " + name + " is already being read");
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file, ec)) {
      if (from) from->fail("cannot read the included file " + file.string());
      throw ReplayError(name, 0, 0, "cannot read the replay file");
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    stack.push_back(canonical);
    parse(text, name, file.parent_path(), stack);
    stack.pop_back();
  }

 private:
  static std::vector<Token> tokens(std::string_view line, const std::string& file, int line_number) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < line.size()) {
      const char c = line[i];
      if (c == ' ' || c == '\t') {
        ++i;
        continue;
      }
      if (c == '#') break;
      Token t;
      t.column = static_cast<int>(i) + 1;
      if (c == '"') {
        t.quoted = true;
        ++i;
        bool closed = false;
        while (i < line.size()) {
          if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\')) {
            t.text += line[i + 1];
            i += 2;
          } else if (line[i] == '\\') {
            throw ReplayError(file, line_number, static_cast<int>(i) + 1,
                              "unknown escape in a string (use \\\" or \\\\)");
          } else if (line[i] == '"') {
            closed = true;
            ++i;
            break;
          } else {
            t.text += line[i++];
          }
        }
        if (!closed) throw ReplayError(file, line_number, t.column, "unterminated string");
      } else {
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '#' && line[i] != '"')
          t.text += line[i++];
      }
      out.push_back(std::move(t));
    }
    return out;
  }

  ReplayPosition at(const Token& t) const { return {file_, line_, t.column}; }

  // The statement's words after the first: exactly `count` (a missing one is reported after the
  // last word, an extra one at itself).
  void expect_words(const std::vector<Token>& w, std::size_t count, const std::string& usage) const {
    if (w.size() < count + 1) {
      const Token& last = w.back();
      ReplayPosition p = at(last);
      p.column += static_cast<int>(last.text.size()) + (last.quoted ? 2 : 0);
      p.fail("missing value: expected " + usage);
    }
    if (w.size() > count + 1) at(w[count + 1]).fail("unexpected '" + shown(w[count + 1].text) + "': expected " + usage);
  }

  std::string word(const Token& t) const {
    if (t.quoted) at(t).fail("expected a word, not a string");
    return t.text;
  }

  std::string string_of(const Token& t) const {
    if (!t.quoted) at(t).fail("expected a double-quoted string");
    return t.text;
  }

  long long integer(const Token& t, long long min, const std::string& what) const {
    long long x = 0;
    const std::string s = word(t);
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || error != std::errc() || end != s.data() + s.size())
      at(t).fail("expected " + what + " (a whole number)");
    if (x < min) at(t).fail(what + " must be >= " + std::to_string(min));
    return x;
  }

  double number(const Token& t, const std::string& what) const {
    double x = 0.0;
    const std::string s = word(t);
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || error != std::errc() || end != s.data() + s.size() || !std::isfinite(x))
      at(t).fail("expected " + what + " (a finite number)");
    return x;
  }

  // A simulated time with its unit: tu, d, h, min or s.
  double time_tu(const Token& t) const {
    const std::string s = word(t);
    static const std::pair<const char*, double> units_tu[] = {{"tu", 1.0},
                                                              {"d", 86400.0 / units::time_unit_s},
                                                              {"h", 3600.0 / units::time_unit_s},
                                                              {"min", 60.0 / units::time_unit_s},
                                                              {"s", 1.0 / units::time_unit_s}};
    for (const auto& [unit, scale] : units_tu) {
      const std::string_view u(unit);
      if (s.size() > u.size() && s.compare(s.size() - u.size(), u.size(), u) == 0) {
        const std::string digits = s.substr(0, s.size() - u.size());
        double x = 0.0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
        if (error == std::errc() && end == digits.data() + digits.size() && std::isfinite(x) && x >= 0.0)
          return x * scale;
      }
    }
    at(t).fail("expected a simulated time >= 0 with a unit: tu, d, h, min or s (e.g. 12.5d, 3000tu)");
  }

  void over_frames(const std::vector<Token>& w, std::size_t first, ReplayStatement& s, const std::string& usage) const {
    if (word(w[first]) != "over") at(w[first]).fail("expected 'over': " + usage);
    s.frames = integer(w[first + 1], 1, "the number of frames");
    if (word(w[first + 2]) != "frames") at(w[first + 2]).fail("expected 'frames': " + usage);
  }

  ReplayParameter parameter(const Token& t) const {
    const std::string name = word(t);
    const auto p = find_replay_parameter(name);
    if (!p) at(t).fail("unknown parameter '" + shown(name) + "'; valid names: " + join(replay_parameter_names()));
    return *p;
  }

  // `set`/`applied` NAME VALUE: fills name, value (normalized) and number.
  void value(const std::vector<Token>& w, ReplayStatement& s) const {
    const ReplayParameter p = parameter(w[1]);
    s.name = w[1].text;
    const std::string text = word(w[2]);
    if (is_numeric(p.kind)) {
      std::string why;
      const auto x = parse_replay_number(p.kind, text, why);
      if (!x) at(w[2]).fail(s.name + ": " + why + ", got '" + shown(text) + "'");
      s.number = *x;
      s.value = shortest_number(*x);
      return;
    }
    const auto& words = replay_parameter_words(p.kind);
    if (std::find(words.begin(), words.end(), text) == words.end())
      at(w[2]).fail(s.name + ": expected one of " + join(words) + ", got '" + shown(text) + "'");
    s.value = text;
  }

  static std::optional<render::MouseButton> button(std::string_view name) {
    if (name == "left") return render::MouseButton::left;
    if (name == "right") return render::MouseButton::right;
    if (name == "middle") return render::MouseButton::middle;
    return std::nullopt;
  }

 public:
  // An input statement (mouse, wheel, key, text; docs/REPLAY.md "Input events") as its event.
  render::InputEvent input_event(const std::vector<Token>& w) const {
    const std::string head = w[0].quoted ? "" : w[0].text;
    if (head == "mouse") {
      if (w.size() < 2) expect_words(w, 1, "mouse move X Y | mouse press BUTTON | mouse release BUTTON");
      const std::string what = word(w[1]);
      if (what == "move") {
        expect_words(w, 3, "mouse move X Y (frame pixels)");
        return render::InputEvent::move(static_cast<float>(number(w[2], "x in pixels")),
                                        static_cast<float>(number(w[3], "y in pixels")));
      }
      if (what == "press" || what == "release") {
        expect_words(w, 2, "mouse " + what + " left|right|middle");
        const auto b = button(word(w[2]));
        if (!b) at(w[2]).fail("unknown button '" + w[2].text + "'; valid: left, right, middle");
        return what == "press" ? render::InputEvent::press(*b) : render::InputEvent::release(*b);
      }
      at(w[1]).fail("unknown mouse action '" + what + "'; valid: move, press, release");
    }
    if (head == "wheel") {
      if (w.size() != 2 && w.size() != 3)
        expect_words(w, w.size() < 2 ? 1 : 2, "wheel VERTICAL [HORIZONTAL] (notches)");
      return render::InputEvent::wheel(static_cast<float>(number(w[1], "notches")),
                                       w.size() == 3 ? static_cast<float>(number(w[2], "notches")) : 0.0f);
    }
    if (head == "key") {
      expect_words(w, 2, "key press|release NAME");
      const std::string what = word(w[1]);
      if (what != "press" && what != "release")
        at(w[1]).fail("unknown key action '" + what + "'; valid: press, release");
      const auto& names = replay_key_names();
      const auto it = std::find(names.begin(), names.end(), word(w[2]));
      if (it == names.end()) at(w[2]).fail("unknown key '" + w[2].text + "'; valid keys: " + join(names));
      const auto key = static_cast<render::OverlayKey>(it - names.begin());
      return what == "press" ? render::InputEvent::key_down(key) : render::InputEvent::key_up(key);
    }
    if (head == "text") {
      expect_words(w, 1, "text \"CHARACTERS\"");
      return render::InputEvent::typed(string_of(w[1]));
    }
    at(w[0]).fail("unknown event '" + shown(w[0].text) + "'; valid: mouse, wheel, key, text");
  }

  // One input statement on its own (live mode's input lines): the tokens of `line`, no includes.
  render::InputEvent input_line(std::string_view line, const std::string& file, int line_number) {
    file_ = file;
    line_ = line_number;
    const std::vector<Token> w = tokens(line, file, line_number);
    if (w.empty()) throw ReplayError(file, line_number, 1, "empty event");
    return input_event(w);
  }

 private:
  void statement(const std::vector<Token>& w, const std::string& file, int line, const fs::path& base_dir,
                 std::vector<fs::path>& stack) {
    if (w.empty()) return;
    file_ = file;
    line_ = line;
    const std::string head = w[0].quoted ? "" : w[0].text;
    ReplayStatement s;
    s.at = at(w[0]);
    s.stamp = stamp_;
    if (is_header(head) && stamp_) at(w[0]).fail("'" + head + "' belongs in the header, before the first time stamp");
    ReplayHeader& h = script_.header;
    if (head == "scenario") {
      expect_words(w, 1, "scenario \"FILE.toml\"");
      if (h.scenario_at)
        at(w[0]).fail("the scenario is already given at line " + std::to_string(h.scenario_at->line) + " of " +
                      h.scenario_at->file);
      h.scenario_as_written = string_of(w[1]);
      h.scenario = (base_dir / h.scenario_as_written).lexically_normal();
      h.scenario_at = at(w[1]);
    } else if (head == "size") {
      expect_words(w, 1, "size WIDTHxHEIGHT");
      int width = 0, height = 0;
      char x = 0, rest = 0;
      const std::string text = word(w[1]);
      if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 || x != 'x')
        at(w[1]).fail("expected WIDTHxHEIGHT such as 640x360, got '" + shown(text) + "'");
      if (width < 2 || height < 2 || width > 16384 || height > 16384 || width % 2 || height % 2)
        at(w[1]).fail("the size needs even sides from 2 to 16384, got " + text);
      h.width_px = width;
      h.height_px = height;
    } else if (head == "fps") {
      expect_words(w, 1, "fps N (1..240)");
      const long long fps = integer(w[1], 1, "fps");
      if (fps > 240) at(w[1]).fail("fps must be 1..240");
      h.fps = static_cast<int>(fps);
    } else if (head == "overlay") {
      expect_words(w, 1, "overlay on|off");
      const std::string v = word(w[1]);
      if (v != "on" && v != "off") at(w[1]).fail("expected on or off, got '" + shown(v) + "'");
      h.overlay = v == "on";
    } else if (head == "time-per-frame") {
      expect_words(w, 1, "time-per-frame TIME (e.g. 20tu)");
      const double t = time_tu(w[1]);
      if (!(t > 0.0)) at(w[1]).fail("the time per frame must be > 0");
      h.time_per_frame_tu = t;
    } else if (head == "speed") {
      expect_words(w, 1, "speed SIMULATED_SECONDS_PER_VIDEO_SECOND");
      const double speed = number(w[1], "the speed");
      if (!(speed > 0.0)) at(w[1]).fail("the speed must be > 0");
      speed_ = speed;
    } else if (head == "frames") {
      expect_words(w, 1, "frames N");
      h.frames = integer(w[1], 1, "the number of frames");
      duration_s_.reset();
    } else if (head == "duration") {
      expect_words(w, 1, "duration SECONDS s (video time, e.g. 20s)");
      std::string text = word(w[1]);
      if (text.size() < 2 || text.back() != 's') at(w[1]).fail("expected a video duration in seconds such as 20s");
      text.pop_back();
      Token digits{text, w[1].column, false};
      const double seconds = number(digits, "a duration");
      if (!(seconds > 0.0)) at(w[1]).fail("the duration must be > 0");
      duration_s_ = seconds;
      h.frames.reset();
    } else if (head == "include") {
      expect_words(w, 1, "include \"FILE.replay\"");
      const fs::path target = base_dir / string_of(w[1]);
      const ReplayPosition from = at(w[1]);
      include(target, target.lexically_normal().string(), stack, &from);
    } else if (head == "@frame" || head == "@t") {
      expect_words(w, 1, head == "@frame" ? "@frame N" : "@t TIME");
      ReplayStamp stamp;
      stamp.at = at(w[0]);
      if (head == "@frame") {
        stamp.frame = integer(w[1], 0, "the frame");
        if (last_frame_ && *stamp.frame < *last_frame_)
          at(w[1]).fail("time stamps must not decrease: frame " + std::to_string(*last_frame_) + " came before");
        last_frame_ = stamp.frame;
      } else {
        stamp.t_tu = time_tu(w[1]);
        if (last_t_tu_ && stamp.t_tu < *last_t_tu_)
          at(w[1]).fail("time stamps must not decrease: a later time came before");
        last_t_tu_ = stamp.t_tu;
      }
      stamp_ = stamp;
    } else if (head == "set" || head == "applied") {
      expect_words(w, 2, head + " NAME VALUE");
      s.kind = head == "set" ? ReplayStatement::Kind::set : ReplayStatement::Kind::applied;
      value(w, s);
      script_.statements.push_back(std::move(s));
    } else if (head == "ramp") {
      const std::string usage = "ramp NAME FROM TO over N frames";
      expect_words(w, 6, usage);
      s.kind = ReplayStatement::Kind::ramp;
      const ReplayParameter p = parameter(w[1]);
      s.name = w[1].text;
      if (!is_numeric(p.kind)) at(w[1]).fail("only numeric parameters can be ramped, and " + s.name + " takes a word");
      std::string why;
      const auto from = parse_replay_number(p.kind, word(w[2]), why);
      if (!from) at(w[2]).fail(s.name + ": " + why + ", got '" + shown(w[2].text) + "'");
      const auto to = parse_replay_number(p.kind, word(w[3]), why);
      if (!to) at(w[3]).fail(s.name + ": " + why + ", got '" + shown(w[3].text) + "'");
      s.number = *from;
      s.number_end = *to;
      over_frames(w, 4, s, usage);
      script_.statements.push_back(std::move(s));
    } else if (head == "pause" || head == "resume") {
      expect_words(w, 0, head);
      s.kind = head == "pause" ? ReplayStatement::Kind::pause : ReplayStatement::Kind::resume;
      script_.statements.push_back(std::move(s));
    } else if (head == "snapshot") {
      expect_words(w, 1, "snapshot \"NAME\"");
      s.kind = ReplayStatement::Kind::snapshot;
      s.text = string_of(w[1]);
      if (s.text.empty() || s.text.find('/') != std::string::npos || s.text == "." || s.text == ".." ||
          s.text.find('\0') != std::string::npos)
        at(w[1]).fail("a snapshot name is a plain file name: not empty, no '/', not '.' or '..'");
      if (s.text.rfind("frame_", 0) == 0)
        at(w[1]).fail("snapshot names starting with frame_ are reserved for the frames");
      if (!snapshot_names_.insert(s.text).second) at(w[1]).fail("snapshot \"" + s.text + "\" is already taken");
      script_.statements.push_back(std::move(s));
    } else if (head == "chapter") {
      expect_words(w, 1, "chapter \"TITLE\"");
      s.kind = ReplayStatement::Kind::chapter;
      s.text = string_of(w[1]);
      script_.statements.push_back(std::move(s));
    } else if (head == "mouse" || head == "wheel" || head == "key" || head == "text") {
      s.kind = ReplayStatement::Kind::input;
      s.event = input_event(w);
      script_.statements.push_back(std::move(s));
    } else if (head == "click") {
      expect_words(w, 1, "click \"WIDGET\"");
      s.kind = ReplayStatement::Kind::click;
      s.text = string_of(w[1]);
      script_.statements.push_back(std::move(s));
    } else if (head == "drag") {
      const std::string usage = "drag \"WIDGET\" FROM TO over N frames (fractions of the widget's width)";
      expect_words(w, 6, usage);
      s.kind = ReplayStatement::Kind::drag;
      s.text = string_of(w[1]);
      s.number = number(w[2], "a fraction 0..1");
      s.number_end = number(w[3], "a fraction 0..1");
      if (s.number < 0.0 || s.number > 1.0) at(w[2]).fail("the fraction must be within 0..1");
      if (s.number_end < 0.0 || s.number_end > 1.0) at(w[3]).fail("the fraction must be within 0..1");
      over_frames(w, 4, s, usage);
      script_.statements.push_back(std::move(s));
    } else {
      at(w[0]).fail("unknown statement '" + shown(w[0].text) + "'; valid statements: " + join(statement_names()));
    }
  }

 public:
  // Throws every error found (ReplayError, in file order, at most 20).
  void finish() {
    ReplayHeader& h = script_.header;
    if (!h.scenario_at && !scenario_failed_)
      record(ReplayError(script_.file.string(), 0, 0, "the header names no scenario (scenario \"FILE.toml\")"));
    errors_.throw_if_any<ReplayError>();
    if (speed_ && !h.time_per_frame_tu) h.time_per_frame_tu = *speed_ / h.fps / units::time_unit_s;
    if (duration_s_) h.frames = std::max<long long>(1, std::llround(*duration_s_ * h.fps));
  }

 private:
  ReplayScript& script_;
  std::string file_;
  int line_ = 0;
  std::optional<ReplayStamp> stamp_;
  std::optional<long long> last_frame_;
  std::optional<double> last_t_tu_, speed_, duration_s_;
  std::set<std::string> snapshot_names_;
  SourceErrorList errors_;
  bool scenario_failed_ = false;  // a bad scenario line: "names no scenario" would repeat it

  void record(const SourceError& e) {
    std::vector<LocatedError> escaped = e.errors();
    for (LocatedError& x : escaped) x.message = printable(x.message);
    errors_.add(SourceError(std::move(escaped), 0));
  }
};

}  // namespace

bool ReplayScript::is_recording() const {
  for (const ReplayStatement& s : statements)
    if (s.kind == ReplayStatement::Kind::applied) return true;
  return false;
}

const std::vector<std::string>& replay_key_names() {
  static const std::vector<std::string> names = {
      "tab",    "left",   "right",     "up",    "down",  "page_up", "page_down",    "home", "end",
      "insert", "delete", "backspace", "space", "enter", "escape",  "keypad_enter", "a",    "c",
      "v",      "x",      "y",         "z",     "ctrl",  "shift",   "alt",          "super"};
  return names;
}

std::string replay_key_name(render::OverlayKey key) { return replay_key_names().at(static_cast<std::size_t>(key)); }

ReplayScript parse_replay_file(const std::filesystem::path& file) {
  ReplayScript script;
  script.file = file;
  Parser parser(script);
  std::vector<fs::path> stack;
  parser.include(file, file.string(), stack, nullptr);
  parser.finish();
  return script;
}

render::InputEvent parse_input_statement(std::string_view line, const std::string& source_name, int line_number) {
  ReplayScript unused;
  return Parser(unused).input_line(line, source_name, line_number);
}

ReplayScript parse_replay_text(std::string_view text, const std::string& source_name,
                               const std::filesystem::path& base_dir) {
  ReplayScript script;
  script.file = source_name;
  Parser parser(script);
  std::vector<fs::path> stack;
  parser.parse(text, source_name, base_dir, stack);
  parser.finish();
  return script;
}

}  // namespace ff
