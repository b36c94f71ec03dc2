// The overlay's controls driven as a person would: pointer moves, presses and releases over
// several frames, aimed at widgets found by path (no pixel coordinates). Checks the parameter
// changes the overlay returns, and the input queue's frame rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "render/gl_context.hpp"
#include "support/overlay_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 640, height = 360;

// The whole pixels a widget covers.
PixelRect pixels_of(const WidgetRect& r) {
  const int x0 = static_cast<int>(std::floor(r.x_min)), y0 = static_cast<int>(std::floor(r.y_min));
  return {x0, y0, static_cast<int>(std::ceil(r.x_max)) - x0, static_cast<int>(std::ceil(r.y_max)) - y0};
}

struct FrameChange {
  int frame = 0;
  ParameterChange change;
};

class OverlayInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = make_gl_context(GlBackend::osmesa, width, height).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }

  // Draws frames until the queued input is used up, then one more; returns the changes made and
  // the frame (counted from 1) each was made in.
  static std::vector<FrameChange> play(OverlayScene& scene) {
    std::vector<FrameChange> changes;
    int frame = 0;
    do {
      std::optional<ParameterChange> change;
      scene.frame(&change);
      ++frame;
      if (change) changes.push_back({frame, *change});
    } while (scene.overlay().pending_input() > 0);
    return changes;
  }

  static WidgetRect widget(OverlayScene& scene, const std::string& path) {
    const auto rect = scene.overlay().widget_rect(path);
    if (!rect) {
      std::string known;
      for (const auto& p : scene.overlay().widget_paths()) known += " \"" + p + "\"";
      ADD_FAILURE() << "no widget \"" << path << "\"; known:" << known;
      return {};
    }
    return *rect;
  }

  // A person's click: move there, press, release (the queue spreads it over frames).
  static void click(OverlayScene& scene, float x, float y) {
    scene.overlay().mouse_move(x, y);
    scene.overlay().mouse_press();
    scene.overlay().mouse_release();
  }

  // A drag of the "Epsilon" slider: press on the grab (fraction 0.5 of the range: the start value
  // 1e-6 is the middle of 1e-9..1e-3), move to `to_fraction` in three steps, one per frame,
  // release, and move the pointer away. Returns the changes; those made before the release have
  // frame -1, the others their frame counted from the release (1).
  static std::vector<FrameChange> drag_epsilon(OverlayScene& scene, double to_fraction) {
    scene.frame();  // lays the widgets out
    const WidgetRect r = widget(scene, "Epsilon");
    Overlay& overlay = scene.overlay();
    overlay.mouse_move(r.slider_x(0.5), r.centre_y());
    overlay.mouse_press();
    std::vector<FrameChange> changes;
    const auto before_release = [&changes](const std::vector<FrameChange>& made) {
      for (const FrameChange& c : made) changes.push_back({-1, c.change});
    };
    before_release(play(scene));
    for (int step = 1; step <= 3; ++step) {
      overlay.mouse_move(r.slider_x(0.5 + (to_fraction - 0.5) * step / 3.0), r.centre_y());
      before_release(play(scene));
    }
    overlay.mouse_release();
    overlay.mouse_move(1.0f, 1.0f);
    for (const FrameChange& c : play(scene)) changes.push_back(c);
    return changes;
  }

  static GlContext* context_;
};
GlContext* OverlayInput::context_ = nullptr;

// The epsilon a drag to pointer x must give, from ImGui's slider rule (WidgetRect::slider_fraction:
// the pointer floored to a pixel, the fraction in float): log10(epsilon) runs linearly over
// -9..-3, and the value applied is the one shown, four significant digits.
double expected_epsilon(const WidgetRect& slider, float x) {
  const double log10_epsilon = -9.0 + 6.0 * static_cast<double>(slider.slider_fraction(x));
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", std::pow(10.0, log10_epsilon));
  return std::strtod(text, nullptr);
}

// The check shared by the drag test and its designed-to-fail variant: one change, made in the
// frame of the release, the single-term law with power 1 and the expected epsilon.
bool is_epsilon_change(const std::vector<FrameChange>& changes, double epsilon) {
  if (changes.size() != 1 || changes[0].frame != 1 || !changes[0].change.thrust_terms ||
      changes[0].change.thrust_terms->size() != 1)
    return false;
  const PowerTerm& term = changes[0].change.thrust_terms->front();
  return term.power == 1.0 && term.coefficient == epsilon && changes[0].change.thrusters.empty() &&
         !changes[0].change.gravity;
}

TEST_F(OverlayInput, DraggingEpsilonChangesItByTheDraggedDecades) {
  OverlayScene scene(*context_, width, height);
  const std::vector<FrameChange> changes = drag_epsilon(scene, 0.75);  // about 1.5 decades up
  const WidgetRect r = widget(scene, "Epsilon");
  const double expected = expected_epsilon(r, r.slider_x(0.75));
  std::printf("slider track %.1f..%.1f px; drag to x = %.2f px: fraction %.6f, expected epsilon %.4g\n", r.track_x_min,
              r.track_x_max, r.slider_x(0.75), r.slider_fraction(r.slider_x(0.75)), expected);
  ASSERT_EQ(changes.size(), 1u);  // nothing while dragging, one change on release
  EXPECT_TRUE(is_epsilon_change(changes, expected)) << describe(changes[0].change);
  // The drag moved log10(epsilon) by 1.5 decades to within the pixel grid's resolution (one pixel
  // of the track is 6 / (track length) decades).
  EXPECT_NEAR(std::log10(expected) + 6.0, 1.5, 6.0 / (r.track_x_max - r.track_x_min));
  std::printf("change: %s\n", describe(changes[0].change).c_str());

  // The slider now shows the edit, although the snapshots still carry 1e-6 (the change has not
  // reached them): its pixels are those of a scene with the new epsilon in force.
  scene.push(overlay_snapshot(20.0));
  const RgbaImage edited = scene.frame();
  OverlayScene other(*context_, width, height, expected);
  const RgbaImage in_force = other.frame();
  EXPECT_EQ(worst_tile_rms(crop(edited, pixels_of(r)), crop(in_force, pixels_of(r))), 0.0);
}

// Designed to fail: a drag to another place (0.76 of the range) must not pass the check.
TEST_F(OverlayInput, DesignedToFailADragElsewhereIsSeen) {
  OverlayScene scene(*context_, width, height);
  const std::vector<FrameChange> changes = drag_epsilon(scene, 0.76);
  ASSERT_EQ(changes.size(), 1u);
  const WidgetRect r = widget(scene, "Epsilon");
  EXPECT_FALSE(is_epsilon_change(changes, expected_epsilon(r, r.slider_x(0.75)))) << describe(changes[0].change);
  EXPECT_TRUE(is_epsilon_change(changes, expected_epsilon(r, r.slider_x(0.76)))) << describe(changes[0].change);
}

TEST_F(OverlayInput, DraggingBeyondTheEndsGivesTheRangeLimits) {
  OverlayScene scene(*context_, width, height);
  std::vector<FrameChange> changes = drag_epsilon(scene, 2.0);  // far past the right end
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_TRUE(is_epsilon_change(changes, 1e-3)) << describe(changes[0].change);
}

TEST_F(OverlayInput, ClickingThrusterCheckboxesTogglesThem) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  const WidgetRect box = widget(scene, "Thrusters/Satellite 1");
  click(scene, box.centre_x(), box.centre_y());
  std::vector<FrameChange> changes = play(scene);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].frame, 3);  // move, press, release: a checkbox toggles on release
  ASSERT_EQ(changes[0].change.thrusters.size(), 1u);
  EXPECT_EQ(changes[0].change.thrusters[0].satellite, 0u);
  EXPECT_FALSE(changes[0].change.thrusters[0].on);
  EXPECT_FALSE(changes[0].change.thrust_terms.has_value());

  // Again: back on. And satellite 3 off, found by its own path.
  click(scene, box.centre_x(), box.centre_y());
  const WidgetRect third = widget(scene, "Thrusters/Satellite 3");
  click(scene, third.centre_x(), third.centre_y());
  changes = play(scene);
  ASSERT_EQ(changes.size(), 2u);
  ASSERT_EQ(changes[0].change.thrusters.size(), 1u);
  EXPECT_TRUE(changes[0].change.thrusters[0].on);
  ASSERT_EQ(changes[1].change.thrusters.size(), 1u);
  EXPECT_EQ(changes[1].change.thrusters[0].satellite, 2u);
  EXPECT_FALSE(changes[1].change.thrusters[0].on);
  EXPECT_EQ(describe(changes[1].change), "satellite 3 thruster off");
}

TEST_F(OverlayInput, TheGravityComboChoosesTheModel) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  const WidgetRect combo = widget(scene, "Gravity");
  click(scene, combo.centre_x(), combo.centre_y());
  EXPECT_TRUE(play(scene).empty());
  scene.frame();  // the popup's first frame only measures it
  const WidgetRect point = widget(scene, "Gravity/point");
  click(scene, point.centre_x(), point.centre_y());
  const std::vector<FrameChange> changes = play(scene);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].change.gravity, GravityKind::point);
  scene.frame();
  EXPECT_FALSE(scene.overlay().widget_rect("Gravity/point").has_value());  // the popup closed
}

TEST_F(OverlayInput, HarmonicsCannotBeChosenWithoutAFieldFile) {
  OverlayScene scene(*context_, width, height);
  Snapshot s = overlay_snapshot(20.0);
  s.harmonics_available = false;
  scene.push(s);
  scene.frame();
  const WidgetRect combo = widget(scene, "Gravity");
  click(scene, combo.centre_x(), combo.centre_y());
  play(scene);
  scene.frame();
  const WidgetRect harmonics = widget(scene, "Gravity/harmonics");
  click(scene, harmonics.centre_x(), harmonics.centre_y());
  EXPECT_TRUE(play(scene).empty());
}

TEST_F(OverlayInput, PowerNZeroIsRefusedAndOtherPowersApplied) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  const WidgetRect r = widget(scene, "Power n");
  Overlay& overlay = scene.overlay();
  const auto drag_power = [&](double fraction) {  // from n = 1 (fraction 4/6 of -3..3)
    overlay.mouse_move(r.slider_x(4.0 / 6.0), r.centre_y());
    overlay.mouse_press();
    overlay.mouse_move(r.slider_x(fraction), r.centre_y());
    overlay.mouse_release();
    overlay.mouse_move(1.0f, 1.0f);
    return play(scene);
  };
  EXPECT_TRUE(drag_power(0.5).empty());                            // n = 0: no force, refused
  const std::vector<FrameChange> changes = drag_power(5.0 / 6.0);  // n = 2
  ASSERT_EQ(changes.size(), 1u);
  ASSERT_TRUE(changes[0].change.thrust_terms.has_value());
  ASSERT_EQ(changes[0].change.thrust_terms->size(), 1u);
  // The pixel grid gives n = 1.99 (within 6 / track length of 2); the quarter steps make it 2.
  EXPECT_EQ(changes[0].change.thrust_terms->front().power, 2.0);
  EXPECT_EQ(changes[0].change.thrust_terms->front().coefficient, 1e-6);  // epsilon kept
}

TEST_F(OverlayInput, PowerNIsFixedUnderTheMeanDirectionCoupling) {
  OverlayScene scene(*context_, width, height);
  Snapshot s = overlay_snapshot(20.0);
  s.thrust_coupling = ThrustCoupling::mean_direction;
  scene.push(s);
  scene.frame();
  const WidgetRect r = widget(scene, "Power n");
  click(scene, r.slider_x(5.0 / 6.0), r.centre_y());
  EXPECT_TRUE(play(scene).empty());
}

TEST_F(OverlayInput, TimeScaleIsUiStateOnly) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  EXPECT_EQ(scene.overlay().time_scale(), 1e5);
  const WidgetRect r = widget(scene, "Time-scale");
  Overlay& overlay = scene.overlay();
  const float x = r.slider_x(0.75);  // about 10^(8 x 0.75) = 1e6
  overlay.mouse_move(x, r.centre_y());
  overlay.mouse_press();
  overlay.mouse_release();
  EXPECT_TRUE(play(scene).empty());  // no parameter change: display only
  char shown[32];
  std::snprintf(shown, sizeof shown, "%.3e", std::pow(10.0, 8.0 * static_cast<double>(r.slider_fraction(x))));
  EXPECT_EQ(scene.overlay().time_scale(), std::strtod(shown, nullptr));
}

// Keys and text as a person types them: Ctrl+click on "Power n" opens a text field, the typed
// value and Enter apply it (in quarter steps; 0 refused).
TEST_F(OverlayInput, TypingAPowerAfterCtrlClick) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  const WidgetRect r = widget(scene, "Power n");
  Overlay& overlay = scene.overlay();
  const auto type_power = [&](const std::string& text) {
    overlay.mouse_move(r.centre_x(), r.centre_y());
    overlay.key_press(OverlayKey::ctrl);
    overlay.mouse_press();
    overlay.mouse_release();
    overlay.key_release(OverlayKey::ctrl);
    overlay.type_text(text);  // replaces the field's text, which the click selected
    overlay.key_press(OverlayKey::enter);
    overlay.key_release(OverlayKey::enter);
    overlay.mouse_move(1.0f, 1.0f);
    return play(scene);
  };
  std::vector<FrameChange> changes = type_power("-1.5");
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(describe(changes[0].change), "thrust 1e-06 Delta^-1.5");
  changes = type_power("2.1");  // to the nearest quarter
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(describe(changes[0].change), "thrust 1e-06 Delta^2");
  EXPECT_TRUE(type_power("0").empty());
}

// The log sliders take typed values too: Ctrl+click on "Epsilon" opens a text field whose value
// (four significant digits, its sign kept: -2e-6 is the attractive law) Enter applies, also
// outside the slider's 1e-9..1e-3; 0 is refused, and Escape leaves the law as it was. The
// variant that must fail: the same typing without Ctrl changes nothing. "Time-scale" takes a
// typed value > 0 the same way.
TEST_F(OverlayInput, TypingEpsilonAndTimeScaleAfterCtrlClick) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  Overlay& overlay = scene.overlay();
  const auto type_into = [&](const std::string& name, const std::string& text, bool ctrl, OverlayKey end_key) {
    const WidgetRect r = widget(scene, name);
    overlay.mouse_move(r.centre_x(), r.centre_y());
    if (ctrl) overlay.key_press(OverlayKey::ctrl);
    overlay.mouse_press();
    overlay.mouse_release();
    if (ctrl) overlay.key_release(OverlayKey::ctrl);
    overlay.type_text(text);
    overlay.key_press(end_key);
    overlay.key_release(end_key);
    overlay.mouse_move(1.0f, 1.0f);
    return play(scene);
  };
  std::vector<FrameChange> changes = type_into("Epsilon", "2.71828e-6", true, OverlayKey::enter);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(describe(changes[0].change), "thrust 2.718e-06 Delta^1");
  changes = type_into("Epsilon", "-3e-2", true, OverlayKey::enter);  // attractive, beyond the slider's range
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(describe(changes[0].change), "thrust -0.03 Delta^1");
  EXPECT_TRUE(type_into("Epsilon", "0", true, OverlayKey::enter).empty());
  EXPECT_TRUE(type_into("Epsilon", "5e-6", true, OverlayKey::escape).empty());
  // Without Ctrl the click is a slider click: no text field takes the typing (the slider jumps to
  // the click and reports that, not the typed value).
  changes = type_into("Epsilon", "5e-6", false, OverlayKey::enter);
  for (const FrameChange& c : changes) EXPECT_NE(describe(c.change), "thrust 5e-06 Delta^1");

  EXPECT_TRUE(type_into("Time-scale", "2.5e3", true, OverlayKey::enter).empty());  // UI state, no change
  EXPECT_EQ(overlay.time_scale(), 2500.0);
  type_into("Time-scale", "-4", true, OverlayKey::enter);
  EXPECT_EQ(overlay.time_scale(), 2500.0);
}

// Typed text and modifier keys reach ImGui without disturbing anything (no text field takes them).
TEST_F(OverlayInput, TextAndModifiersChangeNothingWithoutATextField) {
  OverlayScene scene(*context_, width, height);
  const RgbaImage before = scene.frame();
  scene.overlay().key_press(OverlayKey::shift);
  scene.overlay().type_text("1e-5\u03b8");
  scene.overlay().key_release(OverlayKey::shift);
  EXPECT_TRUE(play(scene).empty());
  const RgbaImage after = scene.frame();
  EXPECT_EQ(std::memcmp(before.rgba.data(), after.rgba.data(), before.rgba.size()), 0);
}

// A scripted change reaching the snapshots shows in the controls.
TEST_F(OverlayInput, ControlsFollowTheParametersInForce) {
  OverlayScene scene(*context_, width, height);
  scene.frame();
  scene.push(overlay_snapshot(20.0, 2e-6));
  const RgbaImage followed = scene.frame();
  OverlayScene other(*context_, width, height, 2e-6);
  const RgbaImage reference = other.frame();
  const WidgetRect r = widget(scene, "Epsilon");
  EXPECT_EQ(worst_tile_rms(crop(followed, pixels_of(r)), crop(reference, pixels_of(r))), 0.0);
  OverlayScene unchanged(*context_, width, height, 1e-6);  // and differ from the old value's
  EXPECT_GT(worst_tile_rms(crop(followed, pixels_of(r)), crop(unchanged.frame(), pixels_of(r))), 20.0);
}

// ---------------------------------------------------------------- the input queue's frame rule
TEST(OverlayInputQueue, SpreadsTransitionsAndMovesOverFrames) {
  InputQueue q;
  q.push(InputEvent::move(10, 10));
  q.push(InputEvent::move(12, 10));
  q.push(InputEvent::press(MouseButton::left));
  q.push(InputEvent::release(MouseButton::left));
  q.push(InputEvent::key_down(OverlayKey::ctrl));
  q.push(InputEvent::typed("a"));
  q.push(InputEvent::move(20, 10));
  std::vector<std::size_t> sizes;
  while (q.pending() > 0) sizes.push_back(q.take_frame().size());
  // {two moves} {press} {release, ctrl, text} {move}
  EXPECT_EQ(sizes, (std::vector<std::size_t>{2, 1, 3, 1}));
  EXPECT_TRUE(q.take_frame().empty());
}

// Designed to fail: the rule must split a press and release of one button, which a queue that
// handed everything to one frame would not.
TEST(OverlayInputQueue, DesignedToFailAPressAndReleaseAreNeverInOneFrame) {
  InputQueue q;
  q.push(InputEvent::press(MouseButton::right));
  q.push(InputEvent::release(MouseButton::right));
  q.push(InputEvent::key_down(OverlayKey::a));
  q.push(InputEvent::key_up(OverlayKey::a));
  const std::vector<InputEvent> first = q.take_frame();
  EXPECT_NE(first.size(), 4u);
  ASSERT_EQ(first.size(), 1u);  // press right; its release starts the next frame
  EXPECT_TRUE(first[0].down);
  EXPECT_EQ(q.take_frame().size(), 2u);  // release right, key a down
  EXPECT_EQ(q.take_frame().size(), 1u);  // key a up
}

}  // namespace
}  // namespace ff::render::test
