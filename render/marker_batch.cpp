#include "render/marker_batch.hpp"

namespace ff::render {

void MarkerBatch::add(const glm::vec3& p, const Colour& fill) {
  vertices_.insert(vertices_.end(), {p.x, p.y, p.z, fill.r, fill.g, fill.b, fill.a});
}

void MarkerBatch::draw(const ShaderProgram& program, const glm::mat4& view_projection, glm::vec2 viewport_px,
                       float radius_px, float outline_px) {
  if (vertices_.empty()) return;
  mesh_.upload(vertices_);
  program.use_with_view(view_projection, viewport_px);
  const GlApi& gl = program.gl();
  gl.Uniform1f(program.uniform("radius_px"), radius_px);
  gl.Uniform1f(program.uniform("outline_px"), outline_px);
  mesh_.draw(GL_POINTS, 0, static_cast<int>(vertices_.size()) / mesh_.floats_per_vertex());
}

}  // namespace ff::render
