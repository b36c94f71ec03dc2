// The live input channel's decoding (app/live/live_input.hpp, through the replay parser's input
// statements): every event kind, its round trip through the recorder's input_statement, malformed
// lines and the size limits, which must reject a whole body.
#include <gtest/gtest.h>

#include <string>

#include "app/live/live_input.hpp"
#include "app/replay/replay_parser.hpp"
#include "app/replay/replay_recorder.hpp"

namespace ff {
namespace {

using render::InputEvent;
using render::MouseButton;
using render::OverlayKey;

bool same_event(const InputEvent& a, const InputEvent& b) {
  return a.kind == b.kind && a.x == b.x && a.y == b.y && a.button == b.button && a.key == b.key && a.down == b.down &&
         a.text == b.text;
}

// Decodes `line` and checks it against `expected`, then that input_statement writes a line that
// decodes to the same event (the recorder's round trip).
bool decodes_to(const std::string& line, const InputEvent& expected) {
  const InputEvent e = decode_input_line(line);
  return same_event(e, expected) && same_event(decode_input_line(input_statement(e)), expected);
}

TEST(LiveInput, EveryEventKindDecodesAndRoundTrips) {
  EXPECT_TRUE(decodes_to("mouse move 100 200", InputEvent::move(100, 200)));
  EXPECT_TRUE(decodes_to("mouse move 10.5 -3", InputEvent::move(10.5f, -3.0f)));
  EXPECT_TRUE(decodes_to("mouse  move   0 0", InputEvent::move(0, 0)));
  EXPECT_TRUE(decodes_to("mouse press left", InputEvent::press(MouseButton::left)));
  EXPECT_TRUE(decodes_to("mouse release right", InputEvent::release(MouseButton::right)));
  EXPECT_TRUE(decodes_to("mouse press middle", InputEvent::press(MouseButton::middle)));
  EXPECT_TRUE(decodes_to("wheel -1", InputEvent::wheel(-1.0f)));
  EXPECT_TRUE(decodes_to("wheel 0.5 2", InputEvent::wheel(0.5f, 2.0f)));
  EXPECT_TRUE(decodes_to("key press tab", InputEvent::key_down(OverlayKey::tab)));
  EXPECT_TRUE(decodes_to("key release delete", InputEvent::key_up(OverlayKey::del)));
  EXPECT_TRUE(decodes_to("key press keypad_enter", InputEvent::key_down(OverlayKey::keypad_enter)));
  EXPECT_TRUE(decodes_to("text \"1e-6\"", InputEvent::typed("1e-6")));
  EXPECT_TRUE(decodes_to("text \"\xce\xb5 \xe2\x86\x92\"", InputEvent::typed("\xce\xb5 \xe2\x86\x92")));  // "ε →"
  EXPECT_TRUE(decodes_to("key press page_up", InputEvent::key_down(OverlayKey::page_up)));
  EXPECT_TRUE(decodes_to("text \"a\\\"b\\\\\"", InputEvent::typed("a\"b\\")));      // escapes as in replay files
  EXPECT_TRUE(decodes_to("mouse\tmove 1 2  # a comment", InputEvent::move(1, 2)));  // the replay syntax: tabs, comments
  // Every key name (the replay parser's, the page's spelling) reads back as itself.
  for (int k = 0; k <= static_cast<int>(OverlayKey::super); ++k) {
    const auto key = static_cast<OverlayKey>(k);
    EXPECT_TRUE(decodes_to("key press " + replay_key_name(key), InputEvent::key_down(key))) << replay_key_name(key);
  }
}

// The check is live: a wrong expectation fails it.
TEST(LiveInput, DecodeCheckRejectsAWrongEvent) {
  EXPECT_FALSE(decodes_to("mouse move 100 200", InputEvent::move(100, 201)));
  EXPECT_FALSE(decodes_to("mouse press left", InputEvent::release(MouseButton::left)));
  EXPECT_FALSE(decodes_to("text \"a\"", InputEvent::typed("b")));
}

TEST(LiveInput, MalformedLinesAreRejected) {
  for (const char* bad : {"",
                          "   ",
                          "mouse",
                          "mouse move",
                          "mouse move 1",
                          "mouse move 1 2 3",
                          "mouse move x 2",
                          "mouse move 1 2e",
                          "mouse move nan 0",
                          "mouse move inf 0",
                          "mouse move 0x10 0",
                          "mouse move 1,5 0",
                          "mouse move 200000 0",
                          "mouse press",
                          "mouse press thumb",
                          "mouse push left",
                          "mouse press left now",
                          "wheel",
                          "wheel a",
                          "wheel 1 2 3",
                          "wheel 101",
                          "key press",
                          "key press f1",
                          "key hold tab",
                          "key press TAB",
                          "text",
                          "text 1e-6",
                          "text \"\"",
                          "text \"abc",
                          "text \"a\"b",
                          "text \"a\" \"b\"",
                          "text \"a\\\"",
                          "text \"a\\b\"",
                          "text \"tab\there\"",
                          "text \"\x01\"",
                          "text \"\xff\"",
                          "text \"\xc0\xaf\"",
                          "text \"\xed\xa0\x80\"",
                          "text \"\xe2\x82\"",
                          "Mouse move 1 2",
                          "click \"Epsilon\"",
                          "set thrust.epsilon 1",
                          "key press page-up"}) {
    EXPECT_THROW(decode_input_line(bad), InputDecodeError) << "accepted: " << bad;
  }
}

TEST(LiveInput, BodiesDecodeInOrderWithLineEnds) {
  const auto events = decode_input_body("mouse move 1 2\r\nmouse press left\n\nmouse release left");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_TRUE(same_event(events[0], InputEvent::move(1, 2)));
  EXPECT_TRUE(same_event(events[1], InputEvent::press(MouseButton::left)));
  EXPECT_TRUE(same_event(events[2], InputEvent::release(MouseButton::left)));
  EXPECT_TRUE(decode_input_body("").empty());
}

TEST(LiveInput, AnyBadLineRejectsTheWholeBodyNamingIt) {
  try {
    decode_input_body("mouse move 1 2\nmouse press left\nwheel up\n");
    FAIL() << "accepted a bad body";
  } catch (const InputDecodeError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(LiveInput, SizeLimitsAreEnforced) {
  std::string body;
  for (std::size_t i = 0; i < kMaxInputEvents; ++i) body += "wheel 1\n";
  EXPECT_EQ(decode_input_body(body).size(), kMaxInputEvents);
  EXPECT_THROW(decode_input_body(body + "wheel 1\n"), InputDecodeError);                         // one event too many
  EXPECT_THROW(decode_input_body(std::string(kMaxInputBodyBytes + 1, '\n')), InputDecodeError);  // too many bytes
  EXPECT_NO_THROW(decode_input_body(std::string(kMaxInputBodyBytes, '\n')));
  const std::string long_move = "mouse move 1 " + std::string(kMaxInputLineBytes, '0');
  EXPECT_THROW(decode_input_line(long_move), InputDecodeError);  // line too long
  EXPECT_NO_THROW(decode_input_line("text \"" + std::string(kMaxInputTextBytes, 'a') + "\""));
  EXPECT_THROW(decode_input_line("text \"" + std::string(kMaxInputTextBytes + 1, 'a') + "\""), InputDecodeError);
  EXPECT_NO_THROW(decode_input_line("mouse move 100000 -100000"));
  EXPECT_NO_THROW(decode_input_line("wheel -100 100"));
}

}  // namespace
}  // namespace ff
