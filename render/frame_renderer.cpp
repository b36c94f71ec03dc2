#include "render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

#include "render/earth_mesh.hpp"
#include "render/earth_texture.hpp"
#include "render/ground_track.hpp"
#include "render/hill_panel.hpp"
#include "render/label_batch.hpp"
#include "render/label_placement.hpp"
#include "render/line_batch.hpp"
#include "render/marker_batch.hpp"
#include "render/offscreen_target.hpp"
#include "render/orbit_camera.hpp"
#include "render/orbit_ring.hpp"
#include "render/orbit_trail.hpp"
#include "render/palette.hpp"
#include "render/scale_bar.hpp"
#include "render/shader_program.hpp"
#include "render/star_field.hpp"
#include "render/text_renderer.hpp"
#include "sim/units.hpp"

namespace ff::render {
namespace {

constexpr float background[3] = {0.012f, 0.016f, 0.03f};
constexpr Colour text_colour{0.92f, 0.94f, 0.97f, 1.0f};
// Opacity of the newest part of a 3D orbit trail (fading linearly to 0 at the trail's end).
constexpr float trail_opacity = 0.85f;
// The lines from satellite 1 to the others.
constexpr Colour kLinkColour{1.0f, 1.0f, 1.0f, 0.45f};
// Opacity of the newest part of a ground track (fading like the trail), and its height above the
// Earth's mesh (R_E): enough for the depth test to keep it in front of the surface it lies on.
constexpr float kGroundTrackOpacity = 0.75f;
constexpr double kGroundTrackLift = 2e-3;

void check_settings(const RenderSettings& s) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("render settings: " + what); };
  if (!(s.camera_zoom > 0.0) || !std::isfinite(s.camera_zoom)) fail("camera zoom must be > 0");
  if (!(s.camera_fov_y_deg > 0.0 && s.camera_fov_y_deg < 170.0)) fail("camera field of view must be in (0, 170) deg");
  if (!std::isfinite(s.camera_azimuth_deg) || !std::isfinite(s.camera_elevation_deg))
    fail("camera azimuth and elevation must be finite");
  if (!(s.trail_length_tu >= 0.0) || !std::isfinite(s.trail_length_tu)) fail("trail length must be >= 0 tu");
  if (s.msaa_samples < 1) fail("MSAA samples must be >= 1");
}

glm::mat4 pixel_projection(int width, int height) {
  return glm::ortho(0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, -1.0f, 1.0f);
}

glm::vec2 size_of(const PixelRect& r) { return {static_cast<float>(r.width), static_cast<float>(r.height)}; }

// The catalogue, or no stars and a warning when it cannot be read (an empty path: none, silently).
std::vector<Star> load_stars(const std::filesystem::path& path, std::vector<std::string>& warnings) {
  if (path.empty()) return {};
  try {
    return read_star_catalogue(path);
  } catch (const std::runtime_error& e) {
    warnings.push_back(std::string(e.what()) + "; no stars");
    return {};
  }
}

}  // namespace

struct FrameRenderer::Impl {
  Impl(GlContext& context, const RenderSettings& settings, const RenderAssets& assets)
      : context(context),
        gl(context.gl()),
        settings(settings),
        style(FrameStyle::for_height(settings.height_px)),
        target(gl, settings.width_px, settings.height_px,
               std::min(settings.msaa_samples, std::max(1, context.limits().max_samples))),
        earth_program(gl, assets.shader_dir, "earth"),
        line_program(gl, assets.shader_dir, "line", ShaderStages::vertex_geometry_fragment),
        marker_program(gl, assets.shader_dir, "marker", ShaderStages::vertex_geometry_fragment),
        label_program(gl, assets.shader_dir, "label"),
        star_program(gl, assets.shader_dir, "star", ShaderStages::vertex_geometry_fragment),
        earth_mesh(gl),
        earth_texture(gl, assets.earth_texture),
        night_texture(gl, assets.night_lights, EarthMap::night),
        stars(gl, load_stars(assets.star_catalogue, warnings)),
        text(gl, assets.font, style.font_px),
        trails_3d(),
        lines_3d(gl),
        markers_3d(gl),
        backgrounds(gl),
        lines_2d(gl),
        markers_2d(gl),
        labels(gl),
        hill(settings.hill_centre, settings.trail_length_tu) {
    if (earth_texture.procedural()) warnings.push_back(earth_texture.warning());
    if (!night_texture.warning().empty()) warnings.push_back(night_texture.warning());
    if (!text.warning().empty()) warnings.push_back(text.warning());
    place_view_and_panel();
  }

  // The 3D view's and the Hill panel's rectangles for the layout in force.
  void place_view_and_panel() {
    const int w = settings.width_px, h = settings.height_px;
    if (settings.hill_layout == HillLayout::split) {
      view = {0, 0, w / 2, h};
      panel = {w / 2, 0, w - w / 2, h};
    } else {
      const int margin = static_cast<int>(style.pad_px);
      const int pw = static_cast<int>(std::lround(0.36 * w)), ph = static_cast<int>(std::lround(0.46 * h));
      view = {0, 0, w, h};
      panel = {w - pw - margin, h - ph - margin, pw, ph};
    }
  }

  void update_camera() {
    const std::size_t n = current.r.size();
    double max_radius = 0.0;
    for (const Vec3& r : current.r) max_radius = std::max(max_radius, r.norm());
    const double aspect = static_cast<double>(view.width) / view.height;
    if (settings.camera_target == CameraTarget::earth) {
      camera = OrbitCamera::around_earth(max_radius, settings, aspect);
      return;
    }
    Vec3 centre = current.r[0];
    if (settings.hill_centre == HillCentre::barycentre) {
      centre = Vec3::Zero();
      for (const Vec3& r : current.r) centre += r;
      centre /= static_cast<double>(n);
    }
    double extent = 0.0;
    for (const Vec3& r : current.r) extent = std::max(extent, (r - centre).norm());
    camera = OrbitCamera::around_formation(centre, HillFrame::of(current.r[0], current.v[0]), extent, max_radius,
                                           settings, aspect);
  }

  // The Earth's mesh is enlarged so that its silhouette lies 2 px outside the true limb: the limb's
  // angular radius grows by d(radius) / (distance to the limb). The extra 1e-4 R_E exceeds the
  // chord sag of the mesh's cells (1 - cos(pi / 256) = 7.5e-5 R_E).
  double earth_mesh_radius() const {
    const double pixel_rad = 2.0 * std::tan(0.5 * settings.camera_fov_y_deg * units::deg) / view.height;
    const double limb_distance = std::sqrt(std::max(camera->eye().squaredNorm() - 1.0, 1e-6));
    return 1.0 + 2.0 * pixel_rad * limb_distance + 1e-4;
  }

  void draw_earth(const glm::mat4& vp) {
    const float c = static_cast<float>(std::cos(current.earth_angle_rad));
    const float s = static_cast<float>(std::sin(current.earth_angle_rad));
    const glm::mat3 fixed_to_inertial(c, s, 0.0f, -s, c, 0.0f, 0.0f, 0.0f, 1.0f);  // columns
    const Vec3 sun = current.sun_direction.normalized();
    const glm::vec3 centre_from_eye = camera->relative(Vec3::Zero());
    earth_program.use();
    gl.UniformMatrix4fv(earth_program.uniform("view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
    gl.UniformMatrix3fv(earth_program.uniform("fixed_to_inertial"), 1, GL_FALSE, glm::value_ptr(fixed_to_inertial));
    gl.Uniform3f(earth_program.uniform("centre_from_eye"), centre_from_eye.x, centre_from_eye.y, centre_from_eye.z);
    gl.Uniform1f(earth_program.uniform("mesh_radius"), static_cast<float>(earth_mesh_radius()));
    gl.Uniform3f(earth_program.uniform("sun_direction"), static_cast<float>(sun.x()), static_cast<float>(sun.y()),
                 static_cast<float>(sun.z()));
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, earth_texture.id());
    gl.Uniform1i(earth_program.uniform("day_map"), 0);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, night_texture.id());
    gl.Uniform1i(earth_program.uniform("night_map"), 1);
    gl.Uniform1f(earth_program.uniform("night_lights"), settings.night_lights ? 1.0f : 0.0f);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    earth_mesh.draw();
    gl.Disable(GL_CULL_FACE);
  }

  // A trail as its Hermite segments, each cut into pieces of at most kTrailPiecePx on screen (a
  // 2-degree segment spans the whole view in the formation camera), so that it reads as a curve.
  // `place` maps a point of the trail (inertial R_E) at Earth angle eta to where it is drawn.
  template <class Place>
  void add_trail(const OrbitTrail& trail, const Rgb8& rgb, float opacity, const glm::mat4& vp, Place place) {
    const auto& vertices = trail.vertices();
    const auto colour_at = [&](double t) { return to_colour(rgb, opacity * static_cast<float>(trail.freshness(t))); };
    const auto at_vertex = [&](std::size_t i) {
      return camera->relative(place(vertices[i].r, vertices[i].earth_angle_rad));
    };
    for (std::size_t i = 1; i < vertices.size(); ++i) {
      const glm::vec3 a = at_vertex(i - 1), b = at_vertex(i);
      const int pieces = pieces_on_screen(a, b, vp);
      glm::vec3 from = a;
      Colour from_colour = colour_at(vertices[i - 1].t_tu);
      for (int j = 1; j <= pieces; ++j) {
        const double s = static_cast<double>(j) / pieces;
        const glm::vec3 to =
            j == pieces ? b
                        : camera->relative(place(trail.point_between(i - 1, s), trail.earth_angle_between(i - 1, s)));
        const Colour next_colour = colour_at(trail.time_between(i - 1, s));
        lines_3d.add_segment(from, from_colour, to, next_colour);
        from = to;
        from_colour = next_colour;
      }
    }
  }

  void add_trails(const glm::mat4& vp) {
    for (std::size_t k = 0; k < trails_3d.size(); ++k)
      add_trail(trails_3d[k], satellite_colour(k), trail_opacity, vp, [](const Vec3& r, double) { return r; });
    if (!settings.ground_tracks) return;
    const double radius = earth_mesh_radius() + kGroundTrackLift, now = current.earth_angle_rad;
    for (std::size_t k = 0; k < trails_3d.size(); ++k)
      add_trail(trails_3d[k], satellite_colour(k), kGroundTrackOpacity, vp,
                [&](const Vec3& r, double then) { return ground_track_point(r, then, now, radius); });
  }

  // Whether this frame shows the rings: automatic looks at the simulated time the frame spans,
  // from the previous frame drawn at another time (before the first, from the time the trails
  // start), so that drawing the same frame again gives the same picture.
  bool rings_shown() {
    if (!last_drawn_t_tu || current.t_tu != *last_drawn_t_tu) {
      frame_span_tu = last_drawn_t_tu ? current.t_tu - *last_drawn_t_tu : current.t_tu - first_pushed_t_tu;
      last_drawn_t_tu = current.t_tu;
    }
    if (settings.orbit_rings != OrbitRings::automatic) return settings.orbit_rings == OrbitRings::on;
    const double a = 1.0 / std::max(2.0 / current.r[0].norm() - current.v[0].squaredNorm(), 1e-12);
    return frame_span_tu > kOrbitRingsFrameFraction * units::two_pi * std::pow(a, 1.5);
  }

  // The ring's segments, each cut like a trail's so that the ellipse reads as a curve when the
  // camera is close to it.
  void add_orbit_ring(const Vec3& r, const Vec3& v, const Rgb8& rgb, const glm::mat4& vp) {
    constexpr float kBaseOpacity = 0.22f;
    const std::optional<OsculatingEllipse> el = osculating_ellipse(r, v);
    if (!el) return;
    const double step = 2.0 * units::pi / el->points;
    const auto colour_at = [&](double f) { return to_colour(rgb, ring_opacity(f, kBaseOpacity, trail_opacity)); };
    for (int i = 0; i < el->points; ++i) {
      const double e0 = el->start_rad + step * i;
      const glm::vec3 a = camera->relative(el->at(e0)), b = camera->relative(el->at(e0 + step));
      const int pieces = pieces_on_screen(a, b, vp);
      glm::vec3 from = a;
      for (int j = 1; j <= pieces; ++j) {
        const double s = static_cast<double>(j) / pieces;
        const glm::vec3 to = j == pieces ? b : camera->relative(el->at(e0 + s * step));
        lines_3d.add_segment(from, colour_at((i + (j - 1.0) / pieces) / el->points), to,
                             colour_at((i + s) / el->points));
        from = to;
      }
    }
  }

  // How many pieces a segment from a to b (eye-relative) is cut into: at most kTrailPiecePx on
  // screen each, the finest where it reaches behind the camera.
  int pieces_on_screen(const glm::vec3& a, const glm::vec3& b, const glm::mat4& vp) const {
    constexpr float kTrailPiecePx = 6.0f;
    constexpr int kMaxPieces = 64;
    const glm::vec4 ca = vp * glm::vec4(a, 1.0f), cb = vp * glm::vec4(b, 1.0f);
    if (ca.w <= 0.0f || cb.w <= 0.0f) return kMaxPieces;
    const glm::vec2 half = 0.5f * size_of(view);
    const glm::vec2 pa = glm::vec2(ca.x / ca.w, ca.y / ca.w) * half, pb = glm::vec2(cb.x / cb.w, cb.y / cb.w) * half;
    return std::clamp(static_cast<int>(std::ceil(glm::length(pb - pa) / kTrailPiecePx)), 1, kMaxPieces);
  }

  void draw_3d() {
    gl.Viewport(view.x, view.gl_y(target.height()), view.width, view.height);
    const glm::mat4 vp = camera->view_projection();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_BLEND);  // the Earth's limb pixels are partly transparent
    if (settings.stars) {
      gl.Disable(GL_DEPTH_TEST);  // at infinity: behind everything drawn after them
      stars.draw(star_program, vp, size_of(view), static_cast<float>(settings.height_px) / 720.0f);
      gl.Enable(GL_DEPTH_TEST);
    }
    if (settings.earth) draw_earth(vp);

    // Trails and markers are tested against the Earth but do not hide one another.
    gl.DepthMask(GL_FALSE);
    lines_3d.clear();
    if (rings_shown())
      for (std::size_t k = 0; k < current.r.size(); ++k)
        add_orbit_ring(current.r[k], current.v[k], satellite_colour(k), vp);
    add_trails(vp);
    if (settings.links)
      for (std::size_t k = 1; k < current.r.size(); ++k)
        lines_3d.add_segment(camera->relative(current.r[0]), kLinkColour, camera->relative(current.r[k]), kLinkColour);
    lines_3d.draw(line_program, vp, size_of(view), style.trail_px);
    markers_3d.clear();
    for (std::size_t k = 0; k < current.r.size(); ++k)
      markers_3d.add(camera->relative(current.r[k]), to_colour(satellite_colour(k)));
    markers_3d.draw(marker_program, vp, size_of(view), style.marker_px, style.marker_outline_px);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_DEPTH_TEST);
  }

  // Time and legend in the upper left corner of the 3D view.
  void emit_view_labels() {
    const float x = static_cast<float>(view.x) + style.pad_px;
    float y = static_cast<float>(view.y) + style.pad_px;
    char time[64];
    std::snprintf(time, sizeof time, "t = %.2f d", units::tu_to_days(current.t_tu));
    text.add_text(labels, x, y, time, text_colour);
    const float line_h = text.line_height_px();
    if (!text.available()) return;
    for (std::size_t k = 0; k < current.r.size(); ++k) {
      y += line_h;
      const float r = 0.75f * style.marker_px;
      markers_2d.add({x + r, y + 0.55f * line_h, 0.0f}, to_colour(satellite_colour(k)));
      text.add_text(labels, x + 2.0f * r + 0.5f * style.pad_px, y, "sat " + std::to_string(k + 1), text_colour);
    }
  }

  // Where satellite k is in the frame, unless it is behind the camera, outside the 3D view or
  // behind the Earth (the segment from the eye to it meets the unit sphere).
  std::optional<glm::vec2> visible_pixel(const Vec3& r) const {
    const std::optional<Vec3> p = camera->project(r, view);
    if (!p || !view.contains(p->x(), p->y())) return std::nullopt;
    const Vec3 eye = camera->eye(), d = r - eye;
    const double b = eye.dot(d), a = d.squaredNorm(), c = eye.squaredNorm() - 1.0;
    const double disc = b * b - a * c;
    if (disc > 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > 0.0 && t < 1.0) return std::nullopt;
    }
    return glm::vec2(static_cast<float>(p->x()), static_cast<float>(p->y()));
  }

  // The satellites' labels and the links' distances, placed so that none covers another or a
  // marker; a label pushed away from its point gets a leader line.
  void emit_satellite_labels() {
    if (!text.available() || (!settings.labels && !settings.links)) return;
    const float gap = 1.2f * style.marker_px;
    const float height = text.line_height_px();
    std::vector<std::optional<glm::vec2>> at(current.r.size());
    std::vector<LabelRequest> markers, requests;
    std::vector<std::string> texts;
    std::vector<Colour> colours;
    for (std::size_t k = 0; k < current.r.size(); ++k) {
      at[k] = visible_pixel(current.r[k]);
      // Under the inset Hill panel a satellite is not seen, so it is not named there either.
      if (at[k] && settings.hill_layout == HillLayout::inset && panel.contains(at[k]->x, at[k]->y)) at[k].reset();
      if (at[k]) markers.push_back({at[k]->x, at[k]->y, 0, 0});
    }
    const auto request = [&](glm::vec2 p, std::string label, Colour colour) {
      requests.push_back({p.x, p.y, text.width_px(label) + 2.0f * style.pad_px * 0.5f, height});
      texts.push_back(std::move(label));
      colours.push_back(colour);
    };
    if (settings.labels)
      for (std::size_t k = 0; k < current.r.size(); ++k)
        if (at[k]) request(*at[k], "sat " + std::to_string(k + 1), to_colour(satellite_colour(k)));
    if (settings.links)
      for (std::size_t k = 1; k < current.r.size(); ++k)
        if (at[0] && at[k] && glm::length(*at[k] - *at[0]) > 6.0f * gap)
          request(0.5f * (*at[0] + *at[k]), format_km(units::re_to_km((current.r[k] - current.r[0]).norm())),
                  text_colour);
    std::vector<LabelBox> keep_clear;
    if (settings.hill_layout == HillLayout::inset)
      keep_clear.push_back({static_cast<float>(panel.x), static_cast<float>(panel.y),
                            static_cast<float>(panel.x + panel.width), static_cast<float>(panel.y + panel.height)});
    const auto placed = place_labels(requests, markers, style.marker_px + 1.0f, view, gap, keep_clear);
    for (std::size_t i = 0; i < placed.size(); ++i) {
      if (!placed[i]) continue;
      const LabelBox& b = placed[i]->box;
      backgrounds.add_rect({b.x0, b.y0}, {b.x1, b.y1}, text.white_uv(), Colour{0.0f, 0.0f, 0.0f, 0.55f});
      text.add_text(labels, 0.5f * (b.x0 + b.x1), b.y0, texts[i], colours[i], HAlign::centre);
      if (placed[i]->leader) {
        const glm::vec2 p(requests[i].x, requests[i].y);
        const glm::vec2 q(std::clamp(p.x, b.x0, b.x1), std::clamp(p.y, b.y0, b.y1));
        lines_2d.add_segment({p, 0.0f}, Colour{1, 1, 1, 0.5f}, {q, 0.0f}, Colour{1, 1, 1, 0.5f});
      }
    }
  }

  void draw_2d() {
    const int w = target.width(), h = target.height();
    gl.Viewport(0, 0, w, h);
    gl.Enable(GL_BLEND);
    backgrounds.clear();
    lines_2d.clear();
    markers_2d.clear();
    labels.clear();
    OverlayLayers layers{backgrounds, lines_2d, markers_2d, labels, text};
    hill.emit(layers, style, settings.hill_layout == HillLayout::split);
    emit_view_labels();
    emit_satellite_labels();
    const glm::mat4 projection = pixel_projection(w, h);
    const glm::vec2 frame(static_cast<float>(w), static_cast<float>(h));
    backgrounds.draw(label_program, projection, text.atlas());
    lines_2d.draw(line_program, projection, frame, style.line_px);
    markers_2d.draw(marker_program, projection, frame, 0.8f * style.marker_px, style.marker_outline_px);
    labels.draw(label_program, projection, text.atlas());
  }

  GlContext& context;
  const GlApi& gl;
  RenderSettings settings;
  FrameStyle style;
  std::vector<std::string> warnings;  // before the members whose set-up may add to it
  OffscreenTarget target;
  ShaderProgram earth_program, line_program, marker_program, label_program, star_program;
  EarthMesh earth_mesh;
  EarthTexture earth_texture, night_texture;
  StarField stars;
  TextRenderer text;
  std::vector<OrbitTrail> trails_3d;
  LineBatch lines_3d;
  MarkerBatch markers_3d;
  LabelBatch backgrounds;
  LineBatch lines_2d;
  MarkerBatch markers_2d;
  LabelBatch labels;
  HillPanel hill;
  PixelRect view, panel;
  Snapshot current;
  bool has_snapshot = false;
  double first_pushed_t_tu = 0.0;         // since the trails last restarted
  std::optional<double> last_drawn_t_tu;  // the time of the last frame drawn
  double frame_span_tu = 0.0;             // and the time it spanned
  std::optional<OrbitCamera> camera;
};

namespace {

// Checks what the constructor needs before any GL object is made.
const RenderSettings& checked(GlContext& context, const RenderSettings& settings) {
  check_settings(settings);
  check_image_size(settings.width_px, settings.height_px, &context.limits());
  context.make_current();
  return settings;
}

}  // namespace

FrameRenderer::FrameRenderer(GlContext& context, const RenderSettings& settings, const RenderAssets& assets)
    : impl_(std::make_unique<Impl>(context, checked(context, settings), assets)) {}

FrameRenderer::~FrameRenderer() { impl_->context.make_current(); }

void FrameRenderer::push(const Snapshot& snapshot) {
  const std::size_t n = snapshot.r.size();
  if (n == 0) throw std::invalid_argument("snapshot has no satellites");
  if (snapshot.v.size() != n)
    throw std::invalid_argument("snapshot has " + std::to_string(n) + " positions but " +
                                std::to_string(snapshot.v.size()) + " velocities");
  if (impl_->settings.hill_centre == HillCentre::satellite1 && snapshot.pairs.size() != n - 1)
    throw std::invalid_argument("snapshot has " + std::to_string(n) + " satellites but " +
                                std::to_string(snapshot.pairs.size()) + " pair diagnostics (expected " +
                                std::to_string(n - 1) + ")");
  Impl& m = *impl_;
  if (!m.has_snapshot || snapshot.t_tu < m.current.t_tu) {
    m.first_pushed_t_tu = snapshot.t_tu;
    m.last_drawn_t_tu.reset();
  }
  m.current = snapshot;
  m.has_snapshot = true;
  if (m.trails_3d.size() != n) m.trails_3d.assign(n, OrbitTrail(m.settings.trail_length_tu));
  for (std::size_t k = 0; k < n; ++k)
    m.trails_3d[k].push(snapshot.t_tu, snapshot.r[k], snapshot.v[k], snapshot.earth_angle_rad);
  m.hill.push(snapshot);
  m.hill.layout(m.panel, m.style, m.text.line_height_px() + m.style.pad_px, m.settings.cross_track);
  m.update_camera();
}

void FrameRenderer::set_view(const RenderSettings& settings) {
  Impl& m = *impl_;
  if (settings.width_px != m.settings.width_px || settings.height_px != m.settings.height_px ||
      settings.msaa_samples != m.settings.msaa_samples || settings.camera_fov_y_deg != m.settings.camera_fov_y_deg)
    throw std::invalid_argument("render settings: set_view cannot change the frame size, MSAA or field of view");
  check_settings(settings);
  const bool new_panel =
      settings.hill_centre != m.settings.hill_centre || settings.trail_length_tu != m.settings.trail_length_tu;
  const bool new_trails = settings.trail_length_tu != m.settings.trail_length_tu;
  m.settings = settings;
  m.place_view_and_panel();
  if (new_panel) m.hill = HillPanel(settings.hill_centre, settings.trail_length_tu);
  if (new_trails) m.trails_3d.clear();
  if (m.has_snapshot) {
    if (new_panel) m.hill.push(m.current);
    m.hill.layout(m.panel, m.style, m.text.line_height_px() + m.style.pad_px, m.settings.cross_track);
    m.update_camera();
  }
}

void FrameRenderer::draw() {
  Impl& m = *impl_;
  if (!m.has_snapshot) throw std::logic_error("FrameRenderer::draw: no snapshot has been pushed");
  m.context.make_current();
  m.gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  m.target.bind_for_drawing();
  m.gl.ClearColor(background[0], background[1], background[2], 1.0f);
  m.gl.ClearDepth(1.0);
  m.gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  m.draw_3d();
  m.draw_2d();
  check_gl_error(m.gl, "drawing the frame");
}

void FrameRenderer::read_rgba(std::vector<std::uint8_t>& rgba) {
  impl_->context.make_current();
  impl_->target.read_rgba(rgba);
}

int FrameRenderer::width() const { return impl_->target.width(); }
int FrameRenderer::height() const { return impl_->target.height(); }
const RenderSettings& FrameRenderer::settings() const { return impl_->settings; }
const std::vector<std::string>& FrameRenderer::warnings() const { return impl_->warnings; }
unsigned FrameRenderer::framebuffer() const { return impl_->target.draw_framebuffer(); }
PixelRect FrameRenderer::view_rect() const { return impl_->view; }
PixelRect FrameRenderer::hill_panel_rect() const { return impl_->panel; }

std::optional<Vec3> FrameRenderer::project(const Vec3& r_inertial) const {
  if (!impl_->camera) throw std::logic_error("FrameRenderer::project: no snapshot has been pushed");
  return impl_->camera->project(r_inertial, impl_->view);
}

Eigen::Vector2d FrameRenderer::project_hill(const Vec3& hill_km) const { return impl_->hill.to_pixel(hill_km); }

std::optional<Eigen::Vector2d> FrameRenderer::project_cross_track(const Vec3& hill_km) const {
  if (!impl_->hill.cross_track_shown()) return std::nullopt;
  return impl_->hill.to_cross_track_pixel(hill_km);
}

double FrameRenderer::cross_track_km_per_px() const { return impl_->hill.cross_track_km_per_px(); }
const std::vector<Vec3>& FrameRenderer::hill_positions_km() const { return impl_->hill.positions_km(); }

const Vec3& FrameRenderer::camera_eye() const {
  if (!impl_->camera) throw std::logic_error("FrameRenderer::camera_eye: no snapshot has been pushed");
  return impl_->camera->eye();
}

}  // namespace ff::render
