#include "render/line_batch.hpp"

namespace ff::render {
namespace {

void put(std::vector<float>& out, const glm::vec3& p, const Colour& c) {
  out.insert(out.end(), {p.x, p.y, p.z, c.r, c.g, c.b, c.a});
}

}  // namespace

void LineBatch::add_segment(const glm::vec3& a, const Colour& ca, const glm::vec3& b, const Colour& cb) {
  put(vertices_, a, ca);
  put(vertices_, b, cb);
}

void LineBatch::draw(const ShaderProgram& program, const glm::mat4& view_projection, glm::vec2 viewport_px,
                     float width_px) {
  if (vertices_.empty()) return;
  mesh_.upload(vertices_);
  program.use_with_view(view_projection, viewport_px);
  const GlApi& gl = program.gl();
  gl.Uniform1f(program.uniform("half_width_px"), 0.5f * width_px);
  mesh_.draw(GL_LINES, 0, static_cast<int>(vertices_.size()) / mesh_.floats_per_vertex());
}

}  // namespace ff::render
