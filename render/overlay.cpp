#include "render/overlay.hpp"

#include <imgui.h>
#include <stb/stb_truetype.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "render/imgui_gl_backend.hpp"
#include "render/overlay_panels.hpp"
#include "render/theta_history.hpp"

namespace ff::render {

namespace {

// 15 px per 720 frame lines, as the renderer's labels, and never below 10 px (legible at 180 lines).
float overlay_font_px(int height_px) {
  return std::max(10.0f, std::round(15.0f * static_cast<float>(height_px) / 720.0f));
}

// Printable ASCII and Latin-1, and the symbols of OverlaySymbols::unicode().
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0394, 0x0394, 0x03B8, 0x03B8, 0x1EBD, 0x1EBD, 0};
constexpr ImWchar kSymbolCodes[] = {0x03B8, 0x1EBD, 0x0394, 0x00B0, 0x00D7, 0x00B1};

// The font file's bytes when it is a TrueType font stb_truetype can read, else empty with `why`
// set (ImGui 1.86 asserts on a font it cannot read, so it is checked here first).
std::vector<unsigned char> read_font(const std::filesystem::path& path, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "cannot read the font " + path.string();
    return {};
  }
  std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  const int offset = data.empty() ? -1 : stbtt_GetFontOffsetForIndex(data.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&info, data.data(), offset)) {
    why = "the font " + path.string() + " is not a TrueType font";
    return {};
  }
  return data;
}

void check_settings(const OverlaySettings& s) {
  if (!(s.frames_per_second > 0.0) || !std::isfinite(s.frames_per_second))
    throw std::invalid_argument("overlay: frames_per_second must be positive and finite");
  if (!(s.time_scale > 0.0) || !std::isfinite(s.time_scale))
    throw std::invalid_argument("overlay: time_scale must be positive and finite");
  if (s.chart_samples < 2) throw std::invalid_argument("overlay: chart_samples must be at least 2");
}

struct ImGuiContextDelete {
  void operator()(ImGuiContext* context) const { ImGui::DestroyContext(context); }
};

// ImGui's current context is a global: every entry point selects this overlay's.
class ContextScope {
 public:
  explicit ContextScope(ImGuiContext* context) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(context);
  }
  ~ContextScope() { ImGui::SetCurrentContext(previous_); }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  ImGuiContext* previous_;
};

}  // namespace

struct Overlay::Impl {
  Impl(GlContext& context_, const OverlaySettings& settings_, const RenderAssets& assets)
      : context(context_),
        settings(settings_),
        area{0, 0, settings_.width_px, settings_.height_px},
        font_px(overlay_font_px(settings_.height_px)),
        history(settings_.chart_samples) {
    controls.time_scale = settings.time_scale;
    imgui.reset(ImGui::CreateContext());
    ContextScope scope(imgui.get());
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing saved or loaded: the same input gives the same frames
    io.LogFilename = nullptr;
    io.BackendRendererName = "formflight GlApi";
    io.DisplaySize = ImVec2(static_cast<float>(settings.width_px), static_cast<float>(settings.height_px));
    io.DeltaTime = static_cast<float>(1.0 / settings.frames_per_second);
    // OverlayKey lists ImGui's named keys in ImGuiKey_ order, so the key map is the identity.
    static_assert(static_cast<int>(OverlayKey::z) == ImGuiKey_Z && ImGuiKey_Z + 1 == ImGuiKey_COUNT);
    for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;

    std::string why;
    font_data = read_font(assets.font, why);
    ImFont* font = nullptr;
    if (!font_data.empty()) {
      ImFontConfig config;
      config.FontDataOwnedByAtlas = false;  // font_data outlives the atlas
      font = io.Fonts->AddFontFromMemoryTTF(font_data.data(), static_cast<int>(font_data.size()), font_px, &config,
                                            kGlyphRanges);
    } else {
      warnings.push_back(why + "; the overlay uses ImGui's built-in font");
      ImFontConfig config;
      config.SizePixels = font_px;
      font = io.Fonts->AddFontDefault(&config);
    }

    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.ScaleAllSizes(font_px / 13.0f);       // ImGui's sizes are made for its 13 px font
    style.Colors[ImGuiCol_WindowBg].w = 0.78f;  // the scene shows through
    // The sliders' grab is see-through, so that the value's digits under it stay readable; its
    // width, which sets the slider's track (and so where a replay's drag lands), is ImGui's.
    style.Colors[ImGuiCol_SliderGrab].w = 0.45f;
    style.Colors[ImGuiCol_SliderGrabActive].w = 0.6f;

    context.make_current();
    backend = std::make_unique<ImGuiGlBackend>(context.gl(), assets.shader_dir, *io.Fonts);
    const bool has_symbols = std::all_of(std::begin(kSymbolCodes), std::end(kSymbolCodes),
                                         [font](ImWchar c) { return font->FindGlyphNoFallback(c) != nullptr; });
    symbols = has_symbols ? OverlaySymbols::unicode() : OverlaySymbols::ascii();
  }

  ~Impl() { context.make_current(); }  // for the backend's GL objects, destroyed next

  void apply_input(const std::vector<InputEvent>& events) {
    ImGuiIO& io = ImGui::GetIO();
    for (const InputEvent& e : events) {
      switch (e.kind) {
        case InputEvent::Kind::mouse_move: io.MousePos = ImVec2(e.x, e.y); break;
        case InputEvent::Kind::mouse_button: io.MouseDown[static_cast<int>(e.button)] = e.down; break;
        case InputEvent::Kind::mouse_wheel:
          io.MouseWheel += e.y;
          io.MouseWheelH += e.x;
          break;
        case InputEvent::Kind::key:
          switch (e.key) {
            case OverlayKey::ctrl: io.KeyCtrl = e.down; break;
            case OverlayKey::shift: io.KeyShift = e.down; break;
            case OverlayKey::alt: io.KeyAlt = e.down; break;
            case OverlayKey::super: io.KeySuper = e.down; break;
            default: io.KeysDown[static_cast<int>(e.key)] = e.down;
          }
          break;
        case InputEvent::Kind::text: io.AddInputCharactersUTF8(e.text.c_str()); break;
      }
    }
  }

  // One ImGui frame up to (not including) Render(): the controls follow the parameters in force
  // when those change, unless the person is holding a widget.
  ParameterChange build_frame(const Snapshot& snapshot) {
    ImGui::GetIO().DeltaTime = static_cast<float>(1.0 / settings.frames_per_second);
    ImGui::NewFrame();
    const ParametersInForce in_force = ParametersInForce::of(snapshot);
    if ((!shown || !(*shown == in_force)) && !ImGui::IsAnyItemActive()) {
      show_parameters(in_force, controls);
      shown = in_force;
    }
    // 20 em wide, narrower on small areas so that the two windows never overlap each other.
    // An area too narrow for two windows of 14 em (where a slider still has room beside its
    // label) gives way to the whole frame.
    const float margin_px = 0.6f * font_px;
    const bool area_fits = static_cast<float>(area.width) >= 28.0f * font_px + 3.0f * margin_px;
    const PixelRect& used = area_fits ? area : PixelRect{0, 0, settings.width_px, settings.height_px};
    const float area_width_px = static_cast<float>(used.width);
    const float width_px = std::min(20.0f * font_px, 0.5f * (area_width_px - 3.0f * margin_px));
    const OverlayLayout layout{static_cast<float>(settings.width_px),
                               static_cast<float>(settings.height_px),
                               static_cast<float>(used.x),
                               area_width_px,
                               status_max_height_px(used, margin_px),
                               font_px,
                               margin_px,
                               width_px};
    rects.clear();
    status_window(snapshot, history, controls, symbols, layout, rects);
    if (!chapter.empty()) chapter_caption(layout);
    return parameter_window(controls, symbols, layout, rects);
  }

  // The room above the Hill panel when it is inset in the columns the windows use (the split
  // layout's panel is beside them): the Status window ends a margin above it.
  float status_max_height_px(const PixelRect& used, float margin_px) const {
    // A split panel starts at the top (y = 0): it is beside the windows, or (a frame too narrow
    // for the area) under them whatever their height.
    const bool below = hill_panel.width > 0 && hill_panel.y > 0 && hill_panel.x < used.x + used.width &&
                       hill_panel.x + hill_panel.width > used.x;
    return below ? std::max(0.0f, static_cast<float>(hill_panel.y) - 2.0f * margin_px) : FLT_MAX;
  }

  // The chapter's caption, centred at the top between the frame's edge and the status window.
  void chapter_caption(const OverlayLayout& layout) {
    const float free_width_px = layout.area_width_px - layout.panel_width_px - 3.0f * layout.margin_px;
    ImGui::SetNextWindowPos(ImVec2(layout.area_x_px + layout.margin_px + 0.5f * free_width_px, layout.margin_px),
                            ImGuiCond_Always, ImVec2(0.5f, 0));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(free_width_px, FLT_MAX));
    constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                       ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                       ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoInputs;
    ImGui::Begin("Chapter", nullptr, flags);
    ImGui::PushTextWrapPos(free_width_px - 2.0f * ImGui::GetStyle().WindowPadding.x);
    ImGui::TextUnformatted(chapter.c_str());
    ImGui::PopTextWrapPos();
    const ImVec2 p = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rects.record("Chapter", {p.x, p.y, p.x + size.x, p.y + size.y, p.x, p.x + size.x});
    ImGui::End();
  }

  GlContext& context;
  OverlaySettings settings;
  PixelRect area;        // where the windows go (set_area)
  PixelRect hill_panel;  // what the Status window keeps clear of (set_area); empty: nothing
  float font_px;
  std::vector<unsigned char> font_data;  // the font atlas refers to it, so it outlives the context
  std::unique_ptr<ImGuiContext, ImGuiContextDelete> imgui;
  std::vector<std::string> warnings;
  OverlaySymbols symbols = OverlaySymbols::ascii();
  std::unique_ptr<ImGuiGlBackend> backend;
  InputQueue input;
  WidgetRects rects;
  ThetaHistory history;
  OverlayControls controls;
  std::optional<Snapshot> current;
  std::optional<ParametersInForce> shown;  // what the controls were last set from
  std::string chapter;                     // the caption shown; empty: none
  bool first_frame = true;
};

namespace {

const OverlaySettings& checked(GlContext& context, const OverlaySettings& settings) {
  check_settings(settings);
  check_image_size(settings.width_px, settings.height_px, &context.limits());
  return settings;
}

}  // namespace

Overlay::Overlay(GlContext& context, const OverlaySettings& settings, const RenderAssets& assets)
    : impl_(std::make_unique<Impl>(context, checked(context, settings), assets)) {}

Overlay::~Overlay() = default;

void Overlay::feed(const InputEvent& event) { impl_->input.push(event); }
std::size_t Overlay::pending_input() const { return impl_->input.pending(); }

void Overlay::push(const Snapshot& snapshot) {
  const std::size_t n = snapshot.r.size();
  if (n == 0 || snapshot.pairs.size() != n - 1)
    throw std::invalid_argument("overlay: the snapshot needs one pair diagnostic per satellite after the first");
  if (!snapshot.has_thruster.empty() && snapshot.has_thruster.size() != n)
    throw std::invalid_argument("overlay: the snapshot's has_thruster must list every satellite (or none: all on)");
  impl_->history.push(snapshot);
  impl_->current = snapshot;
}

void Overlay::add_sample(const Snapshot& snapshot) { impl_->history.add_sample(snapshot); }

std::optional<ParameterChange> Overlay::draw(unsigned framebuffer) {
  Impl& m = *impl_;
  if (!m.current) throw std::logic_error("Overlay::draw: no snapshot has been pushed");
  m.context.make_current();
  ContextScope scope(m.imgui.get());
  if (m.first_frame) {
    // New auto-sized windows are measured in their first frame and shown from the second: this
    // frame, without input, measures them so that the first frame drawn shows them.
    m.build_frame(*m.current);
    ImGui::EndFrame();
    m.first_frame = false;
  }
  m.apply_input(m.input.take_frame());
  m.controls.layers_changed = m.controls.header_toggled = false;
  ParameterChange change = m.build_frame(*m.current);
  if (m.controls.header_toggled) {
    // A header opened or closed: the auto-sized window takes its new size in the next ImGui frame,
    // so one more, without new input, places the widgets where this frame shows them (a replay's
    // click on "View/Stars" right after "View" then finds it on screen).
    ImGui::EndFrame();
    const ParameterChange again = m.build_frame(*m.current);
    if (again.thrust_terms) change.thrust_terms = again.thrust_terms;
    change.thrusters.insert(change.thrusters.end(), again.thrusters.begin(), again.thrusters.end());
    if (again.gravity) change.gravity = again.gravity;
  }
  ImGui::Render();
  const GlApi& gl = m.context.gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  m.backend->render(*ImGui::GetDrawData(), m.settings.width_px, m.settings.height_px);
  if (change.empty()) return std::nullopt;
  return change;
}

std::optional<WidgetRect> Overlay::widget_rect(std::string_view path) const { return impl_->rects.find(path); }
std::vector<std::string> Overlay::widget_paths() const { return impl_->rects.paths(); }
double Overlay::time_scale() const { return impl_->controls.time_scale; }
void Overlay::set_time_scale(double seconds_per_second) {
  if (!(seconds_per_second > 0.0) || !std::isfinite(seconds_per_second))
    throw std::invalid_argument("overlay: the time-scale must be positive and finite");
  impl_->controls.time_scale = seconds_per_second;
}
void Overlay::set_chapter(std::string caption) { impl_->chapter = std::move(caption); }
void Overlay::set_view_layers(const ViewLayers& layers) { impl_->controls.layers = layers; }
std::optional<ViewLayers> Overlay::view_change() const {
  if (!impl_->controls.layers_changed) return std::nullopt;
  return impl_->controls.layers;
}

void Overlay::set_area(const PixelRect& area, const PixelRect& hill_panel) {
  const OverlaySettings& s = impl_->settings;
  if (area.x < 0 || area.width < 1 || area.x + area.width > s.width_px)
    throw std::invalid_argument("overlay area " + std::to_string(area.x) + "+" + std::to_string(area.width) +
                                " is not within the frame's " + std::to_string(s.width_px) + " px");
  impl_->area = area;
  impl_->hill_panel = hill_panel;
}
const std::string& Overlay::chapter() const { return impl_->chapter; }
float Overlay::font_px() const { return impl_->font_px; }
const std::vector<std::string>& Overlay::warnings() const { return impl_->warnings; }

}  // namespace ff::render
