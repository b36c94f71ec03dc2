// The replay parser: every statement, every error with its FILE:LINE:COL, includes and include
// cycles, and the recorder's text read back as the same timeline.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/live/live_producer.hpp"
#include "app/replay/replay_parameters.hpp"
#include "app/replay/replay_recorder.hpp"
#include "sim/units.hpp"
#include "support/replay_support.hpp"

namespace ff::test {
namespace {

using Kind = ReplayStatement::Kind;

// The message a text gives, or "" when it parses.
std::string error_of(const std::string& text, const std::filesystem::path& base = ".") {
  try {
    parse_replay_text(text, "bad.replay", base);
  } catch (const ReplayError& e) {
    return e.what();
  }
  return "";
}

// Whether `text` fails at exactly `position` ("bad.replay:L:C") with a message containing `part`.
bool fails_at(const std::string& text, const std::string& position, const std::string& part) {
  const std::string e = error_of(text);
  return e.rfind(position + ": ", 0) == 0 && e.find(part) != std::string::npos;
}

const std::string kHead = "scenario \"s.toml\"\n";

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

TEST(ReplayParser, EveryStatement) {
  const std::string text = kHead +
                           "size 640x360   # a comment\n"
                           "fps 25\n"
                           "overlay off\n"
                           "time-per-frame 0.5d\n"
                           "frames 100\n"
                           "\n"
                           "set thrust.epsilon 2e-6\n"
                           "@frame 3\n"
                           "set thrust.power -1\n"
                           "set thruster.2 off\n"
                           "set gravity harmonics\n"
                           "set time-scale 86400\n"
                           "set camera.target earth\n"
                           "set camera.azimuth 30deg\n"
                           "set camera.elevation -20\n"
                           "set camera.zoom 2\n"
                           "set layout split\n"
                           "set hill.centre barycentre\n"
                           "@t 12.5d\n"
                           "ramp thrust.epsilon 1e-6 5e-6 over 120 frames\n"
                           "pause\n"
                           "resume\n"
                           "snapshot \"a b\"\n"
                           "chapter \"Say \\\"hi\\\" # not a comment\"\n"
                           "@t 3000tu\n"
                           "mouse move 100 200.5\n"
                           "mouse press left\n"
                           "mouse release right\n"
                           "wheel -1\n"
                           "wheel 1 2\n"
                           "key press tab\n"
                           "key release keypad_enter\n"
                           "text \"1e-6\"\n"
                           "click \"Thrusters/Satellite 1\"\n"
                           "drag \"Epsilon\" 0.25 0.75 over 10 frames\n"
                           "applied thrust.epsilon 3.338e-05\n";
  const ReplayScript s = parse_replay_text(text, "all.replay", "/base");
  EXPECT_EQ(s.header.scenario, std::filesystem::path("/base/s.toml"));
  EXPECT_EQ(s.header.width_px, 640);
  EXPECT_EQ(s.header.height_px, 360);
  EXPECT_EQ(s.header.fps, 25);
  EXPECT_FALSE(s.header.overlay);
  // 0.5 d = 43200 s / 806.811064922699 s per tu.
  EXPECT_DOUBLE_EQ(*s.header.time_per_frame_tu, 43200.0 / 806.811064922699);
  EXPECT_EQ(*s.header.frames, 100);
  ASSERT_EQ(s.statements.size(), 27u);
  EXPECT_FALSE(s.statements[0].stamp);  // before the first stamp: frame 0
  EXPECT_EQ(s.statements[0].value, "2e-06");
  EXPECT_EQ(*s.statements[1].stamp->frame, 3);
  EXPECT_EQ(s.statements[2].name, "thruster.2");
  EXPECT_EQ(s.statements[2].value, "off");
  EXPECT_EQ(s.statements[6].number, 30.0);
  EXPECT_EQ(s.statements[7].number, -20.0);
  const ReplayStatement& ramp = s.statements[11];
  EXPECT_EQ(ramp.kind, Kind::ramp);
  EXPECT_DOUBLE_EQ(ramp.stamp->t_tu, 12.5 * 86400.0 / 806.811064922699);
  EXPECT_EQ(ramp.number, 1e-6);
  EXPECT_EQ(ramp.number_end, 5e-6);
  EXPECT_EQ(ramp.frames, 120);
  EXPECT_EQ(s.statements[12].kind, Kind::pause);
  EXPECT_EQ(s.statements[13].kind, Kind::resume);
  EXPECT_EQ(s.statements[14].text, "a b");
  EXPECT_EQ(s.statements[15].text, "Say \"hi\" # not a comment");
  const auto& move = s.statements[16].event;
  EXPECT_EQ(move.kind, render::InputEvent::Kind::mouse_move);
  EXPECT_EQ(move.y, 200.5f);
  EXPECT_TRUE(s.statements[17].event.down);
  EXPECT_EQ(s.statements[18].event.button, render::MouseButton::right);
  EXPECT_EQ(s.statements[20].event.x, 2.0f);
  EXPECT_EQ(s.statements[21].event.key, render::OverlayKey::tab);
  EXPECT_EQ(s.statements[22].event.key, render::OverlayKey::keypad_enter);
  EXPECT_EQ(s.statements[23].event.text, "1e-6");
  EXPECT_EQ(s.statements[24].kind, Kind::click);
  EXPECT_EQ(s.statements[24].text, "Thrusters/Satellite 1");
  EXPECT_EQ(s.statements[25].kind, Kind::drag);
  EXPECT_EQ(s.statements[25].number_end, 0.75);
  EXPECT_EQ(s.statements[25].frames, 10);
  EXPECT_EQ(s.statements[26].kind, Kind::applied);
  EXPECT_TRUE(s.is_recording());
}

TEST(ReplayParser, SpeedAndDurationHeaders) {
  const ReplayScript s = parse_replay_text(kHead + "fps 30\nspeed 86400\nduration 20s\n", "x.replay", ".");
  EXPECT_DOUBLE_EQ(*s.header.time_per_frame_tu, 86400.0 / 30.0 / 806.811064922699);
  EXPECT_EQ(*s.header.frames, 600);
}

struct BadLine {
  std::string text, position, part;
};

// Every error, at the word that causes it.
TEST(ReplayParser, EveryErrorAtItsPosition) {
  const std::vector<BadLine> cases = {
      {"size 640x360\n", "bad.replay", "names no scenario"},
      {kHead + "sise 640x360\n", "bad.replay:2:1", "unknown statement 'sise'; valid statements: scenario, size"},
      {kHead + "set thrust.epsilom 1e-6\n", "bad.replay:2:5",
       "unknown parameter 'thrust.epsilom'; valid names: thrust.epsilon, thrust.power, thruster.K, gravity, "
       "time-scale, "
       "camera.target, camera.azimuth, camera.elevation, camera.zoom, layout, hill.centre"},
      {kHead + "set thruster.0 off\n", "bad.replay:2:5", "unknown parameter 'thruster.0'"},
      {kHead + "set thruster.1 of\n", "bad.replay:2:16", "expected one of on, off, got 'of'"},
      {kHead + "set gravity j3\n", "bad.replay:2:13", "expected one of point, j2, harmonics"},
      {kHead + "set thrust.epsilon abc\n", "bad.replay:2:20", "expected a finite number"},
      {kHead + "set thrust.power 0\n", "bad.replay:2:18", "power n = 0"},
      {kHead + "set time-scale -1\n", "bad.replay:2:16", "expected a number > 0"},
      {kHead + "set camera.elevation 95deg\n", "bad.replay:2:22", "-89deg..89deg"},
      {kHead + "set camera.azimuth 30rad\n", "bad.replay:2:20", "expected an angle such as 30deg"},
      {kHead + "set camera.zoom\n", "bad.replay:2:16", "missing value: expected set NAME VALUE"},
      {kHead + "set camera.zoom 2 3\n", "bad.replay:2:19", "unexpected '3'"},
      {kHead + "size 641x360\n", "bad.replay:2:6", "even sides"},
      {kHead + "size big\n", "bad.replay:2:6", "expected WIDTHxHEIGHT"},
      {kHead + "fps 0\n", "bad.replay:2:5", "fps must be >= 1"},
      {kHead + "fps 300\n", "bad.replay:2:5", "fps must be 1..240"},
      {kHead + "overlay maybe\n", "bad.replay:2:9", "expected on or off"},
      {kHead + "time-per-frame 20\n", "bad.replay:2:16", "with a unit: tu, d, h, min or s"},
      {kHead + "time-per-frame 0tu\n", "bad.replay:2:16", "must be > 0"},
      {kHead + "frames 0\n", "bad.replay:2:8", "must be >= 1"},
      {kHead + "duration 20\n", "bad.replay:2:10", "seconds such as 20s"},
      {kHead + "scenario \"t.toml\"\n", "bad.replay:2:1", "the scenario is already given at line 1"},
      {kHead + "scenario t.toml\n", "bad.replay:2:1", "already given"},
      {"scenario t.toml\n", "bad.replay:1:10", "expected a double-quoted string"},
      {kHead + "@frame 5\nsize 640x360\n", "bad.replay:3:1", "belongs in the header"},
      {kHead + "@frame 5\n@frame 4\n", "bad.replay:3:8", "must not decrease"},
      {kHead + "@t 2d\n@t 1d\n", "bad.replay:3:4", "must not decrease"},
      {kHead + "@t 2 d\n", "bad.replay:2:6", "unexpected 'd'"},
      {kHead + "@t 2x\n", "bad.replay:2:4", "with a unit"},
      {kHead + "@frame -1\n", "bad.replay:2:8", "must be >= 0"},
      {kHead + "ramp gravity point j2 over 3 frames\n", "bad.replay:2:6", "only numeric parameters can be ramped"},
      {kHead + "ramp camera.zoom 1 2 in 3 frames\n", "bad.replay:2:22", "expected 'over'"},
      {kHead + "ramp camera.zoom 1 2 over 0 frames\n", "bad.replay:2:27", "must be >= 1"},
      {kHead + "ramp camera.zoom 1 -2 over 3 frames\n", "bad.replay:2:20", "expected a number > 0"},
      {kHead + "pause now\n", "bad.replay:2:7", "unexpected 'now'"},
      {kHead + "snapshot \"a/b\"\n", "bad.replay:2:10", "plain file name"},
      {kHead + "snapshot \"..\"\n", "bad.replay:2:10", "plain file name"},
      {kHead + "snapshot \"frame_000001\"\n", "bad.replay:2:10", "reserved for the frames"},
      {kHead + "snapshot \"x\"\nsnapshot \"x\"\n", "bad.replay:3:10", "already taken"},
      {kHead + "chapter \"open\n", "bad.replay:2:9", "unterminated string"},
      {kHead + "chapter \"a\\nb\"\n", "bad.replay:2:11", "unknown escape"},
      {kHead + "mouse jump 1 2\n", "bad.replay:2:7", "unknown mouse action 'jump'; valid: move, press, release"},
      {kHead + "mouse move 1\n", "bad.replay:2:13", "missing value"},
      {kHead + "mouse press thumb\n", "bad.replay:2:13", "unknown button 'thumb'; valid: left, right, middle"},
      {kHead + "wheel\n", "bad.replay:2:6", "missing value"},
      {kHead + "key press f13\n", "bad.replay:2:11", "unknown key 'f13'; valid keys: tab, left, right"},
      {kHead + "key hold tab\n", "bad.replay:2:5", "unknown key action 'hold'"},
      {kHead + "text hello\n", "bad.replay:2:6", "expected a double-quoted string"},
      {kHead + "click Epsilon\n", "bad.replay:2:7", "expected a double-quoted string"},
      {kHead + "drag \"Epsilon\" 0.2 1.5 over 3 frames\n", "bad.replay:2:20", "within 0..1"},
      {kHead + "applied thrust.epsilon x\n", "bad.replay:2:24", "expected a finite number"},
      {kHead + "include \"missing.replay\"\n", "bad.replay:2:9", "cannot read the included file"},
  };
  for (const BadLine& c : cases) {
    EXPECT_TRUE(fails_at(c.text, c.position, c.part))
        << "text:\n"
        << c.text << "gave: " << error_of(c.text) << "\nexpected at " << c.position << ": ..." << c.part;
  }
}

TEST(ReplayParser, EveryBadLineIsReportedAtOnceInFileOrder) {
  const std::string text = kHead + "fps 0\nsize big\n@frame 2\nset thrust.epsilom 1e-6\npause now\n";
  EXPECT_EQ(error_of(text),
            "bad.replay:2:5: fps must be >= 1\n"
            "bad.replay:3:6: expected WIDTHxHEIGHT such as 640x360, got 'big'\n"
            "bad.replay:5:5: unknown parameter 'thrust.epsilom'; valid names: " +
                join_names(replay_parameter_names()) +
                "\n"
                "bad.replay:6:7: unexpected 'now': expected pause");
  // A bad scenario line is not also "names no scenario"; a file without one says so after the rest.
  EXPECT_EQ(error_of("scenario t.toml\n"), "bad.replay:1:10: expected a double-quoted string");
  EXPECT_EQ(error_of("fps 0\n"),
            "bad.replay:1:5: fps must be >= 1\nbad.replay: the header names no scenario "
            "(scenario \"FILE.toml\")");
  // At most 20 are listed.
  std::string many = kHead;
  for (int k = 0; k < 25; ++k) many += "fps 0\n";
  const std::string e = error_of(many);
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 20) << e;
  EXPECT_NE(e.find("\nbad.replay: 5 more errors not shown"), std::string::npos) << e;
}

TEST(ReplayParser, BinaryGarbageIsQuotedAndShortened) {
  std::string garbage = kHead;
  garbage += "\x1b[2J\x01\xff";
  garbage += std::string(100, 'A');
  garbage += "\n";
  const std::string e = error_of(garbage);
  EXPECT_EQ(
      e.rfind("bad.replay:2:1: unknown statement '\\x1B[2J\\x01\\xFFAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA... (106 bytes)'",
              0),
      0u)
      << e;
  for (char c : e) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7f)) << static_cast<int>(c);
}

// Designed to fail: the position check rejects a message at another column or line.
TEST(ReplayParser, PositionCheckRejectsAWrongPosition) {
  const std::string text = kHead + "set thrust.epsilom 1e-6\n";
  EXPECT_TRUE(fails_at(text, "bad.replay:2:5", "unknown parameter"));
  EXPECT_FALSE(fails_at(text, "bad.replay:2:6", "unknown parameter"));
  EXPECT_FALSE(fails_at(text, "bad.replay:1:5", "unknown parameter"));
  EXPECT_FALSE(fails_at(text, "bad.replay:2:5", "unknown statement"));
  EXPECT_FALSE(fails_at(kHead + "set thrust.epsilon 1e-6\n", "bad.replay:2:5", ""));
}

TEST(ReplayParser, IncludesAreTextualAndRelativeToTheIncludingFile) {
  TempDir dir;
  std::filesystem::create_directories(dir / "sub");
  write_text(dir / "main.replay", kHead + "include \"sub/a.replay\"\n@frame 4\nset camera.zoom 3\n");
  write_text(dir / "sub" / "a.replay", "size 640x360\n@frame 2\ninclude \"b.replay\"\n");
  write_text(dir / "sub" / "b.replay", "set camera.zoom 2  # from b\n");
  const ReplayScript s = parse_replay_file(dir / "main.replay");
  EXPECT_EQ(s.header.width_px, 640);
  ASSERT_EQ(s.statements.size(), 2u);
  EXPECT_EQ(*s.statements[0].stamp->frame, 2);  // the stamp of the including file carries into the include
  EXPECT_EQ(s.statements[0].at.file, (dir / "sub" / "b.replay").lexically_normal().string());
  EXPECT_EQ(s.statements[0].at.line, 1);
  EXPECT_EQ(*s.statements[1].stamp->frame, 4);
  EXPECT_EQ(s.header.scenario, (dir.path() / "s.toml").lexically_normal());

  // An error inside an include names the included file and its line.
  write_text(dir / "sub" / "b.replay", "\n  set camera.zoom -2\n");
  try {
    parse_replay_file(dir / "main.replay");
    ADD_FAILURE() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "sub" / "b.replay").string() + ":2:19: camera.zoom", 0), 0u)
        << e.what();
  }
}

TEST(ReplayParser, IncludeCyclesAreErrors) {
  TempDir dir;
  write_text(dir / "a.replay", kHead + "include \"b.replay\"\n");
  write_text(dir / "b.replay", "\ninclude \"a.replay\"\n");
  try {
    parse_replay_file(dir / "a.replay");
    ADD_FAILURE() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "b.replay").string() + ":2:9: include cycle: " +
                                         (dir / "a.replay").string() + " is already being read");
  }
  write_text(dir / "self.replay", kHead + "include \"self.replay\"\n");
  EXPECT_THROW(parse_replay_file(dir / "self.replay"), ReplayError);
}

// What the recorder writes reads back as the same statements, and written again is the same text.
TEST(ReplayParser, RecorderTextReadsBackTheSame) {
  TempDir dir;
  ReplayRecorder recorder({dir / "scenarios" / "s.toml", 320, 180, 30, true, 0.125, 50, std::nullopt});
  recorder.statement(0, "chapter \"A \\\"quoted\\\" title\"");
  recorder.statement(3, "set thrust.epsilon 2e-06");
  recorder.applied(3, "thrust.epsilon", "2e-06");
  recorder.input(3, render::InputEvent::move(12.5f, 40.0f));
  recorder.input(3, render::InputEvent::press(render::MouseButton::left));
  recorder.input(4, render::InputEvent::wheel(-1.0f, 0.5f));
  recorder.input(4, render::InputEvent::key_down(render::OverlayKey::page_up));
  recorder.input(4, render::InputEvent::typed("1e-6 \"x\""));
  recorder.overlay_applied(4, "thruster.2", "off");
  const std::string text = recorder.text(dir / "out");
  EXPECT_NE(text.find("scenario \"../scenarios/s.toml\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("time-per-frame 0.125tu\n"), std::string::npos);
  EXPECT_NE(
      text.find(
          "@frame 3\nset thrust.epsilon 2e-06\napplied thrust.epsilon 2e-06\nmouse move 12.5 40\nmouse press left\n"),
      std::string::npos)
      << text;
  const ReplayScript s = parse_replay_text(text, "rec.replay", dir / "out");
  ASSERT_EQ(s.statements.size(), 9u);
  EXPECT_EQ(s.statements[0].text, "A \"quoted\" title");
  EXPECT_EQ(s.statements[6].event.key, render::OverlayKey::page_up);
  EXPECT_EQ(s.statements[7].event.text, "1e-6 \"x\"");
  EXPECT_EQ(s.statements[8].name, "thruster.2");
  EXPECT_EQ(s.header.scenario, (dir.path() / "scenarios" / "s.toml").lexically_normal());
  // Written again from what was read: the same text.
  ReplayRecorder again(
      {s.header.scenario, 320, 180, 30, true, *s.header.time_per_frame_tu, *s.header.frames, std::nullopt});
  for (const ReplayStatement& st : s.statements) {
    const long long q = st.stamp ? *st.stamp->frame : 0;
    if (st.kind == Kind::chapter) again.statement(q, "chapter " + quoted(st.text));
    if (st.kind == Kind::set) again.statement(q, "set " + st.name + " " + st.value);
    if (st.kind == Kind::applied && st.name == "thrust.epsilon") again.applied(q, st.name, st.value);
    if (st.kind == Kind::input) again.input(q, st.event);
    if (st.kind == Kind::applied && st.name == "thruster.2") again.overlay_applied(q, st.name, st.value);
  }
  EXPECT_EQ(again.text(dir / "out"), text);
}

// A live session's pace is written as the speed the user set; read back it gives the session's
// time per frame to the bit (the parser and the live producer compute S / fps / time unit).
TEST(ReplayParser, RecordedSpeedReadsBackToTheSessionsTimePerFrame) {
  TempDir dir;
  const double speed = 5.0 * 24 * units::time_unit_s;  // 5 tu per frame at 24 fps
  const double frame_tu = LiveProducer::frame_tu(speed, 24);
  ReplayRecorder recorder({dir / "s.toml", 320, 180, 24, true, frame_tu, 3, speed});
  const std::string text = recorder.text(dir.path());
  EXPECT_NE(text.find("\nspeed " + shortest_number(speed) + "\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("time-per-frame"), std::string::npos) << text;
  const ReplayScript s = parse_replay_text(text, "rec.replay", dir.path());
  ASSERT_TRUE(s.header.time_per_frame_tu);
  EXPECT_EQ(*s.header.time_per_frame_tu, frame_tu);
}

TEST(ReplayParser, ParameterNamesAndNumbers) {
  EXPECT_EQ(find_replay_parameter("thruster.12")->satellite, 12);
  EXPECT_FALSE(find_replay_parameter("thruster.01"));
  EXPECT_FALSE(find_replay_parameter("thruster."));
  EXPECT_EQ(shortest_number(0.1), "0.1");
  EXPECT_EQ(shortest_number(2e-6), "2e-06");
  std::string why;
  EXPECT_EQ(*parse_replay_number(ReplayParameterKind::camera_azimuth, "-30deg", why), -30.0);
  EXPECT_FALSE(parse_replay_number(ReplayParameterKind::camera_zoom, "0", why));
}

}  // namespace
}  // namespace ff::test
