#include "render/label_batch.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace ff::render {

void LabelBatch::add_quad(glm::vec2 p0, glm::vec2 p1, glm::vec2 uv0, glm::vec2 uv1, const Colour& c) {
  const auto put = [&](float x, float y, float u, float v) {
    vertices_.insert(vertices_.end(), {x, y, u, v, c.r, c.g, c.b, c.a});
  };
  put(p0.x, p0.y, uv0.x, uv0.y);
  put(p1.x, p0.y, uv1.x, uv0.y);
  put(p1.x, p1.y, uv1.x, uv1.y);
  put(p0.x, p0.y, uv0.x, uv0.y);
  put(p1.x, p1.y, uv1.x, uv1.y);
  put(p0.x, p1.y, uv0.x, uv1.y);
}

void LabelBatch::draw(const ShaderProgram& program, const glm::mat4& projection, GLuint atlas) {
  if (vertices_.empty()) return;
  mesh_.upload(vertices_);
  program.use();
  const GlApi& gl = program.gl();
  gl.UniformMatrix4fv(program.uniform("projection"), 1, GL_FALSE, glm::value_ptr(projection));
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, atlas);
  gl.Uniform1i(program.uniform("atlas"), 0);
  mesh_.draw(GL_TRIANGLES, 0, static_cast<int>(vertices_.size()) / mesh_.floats_per_vertex());
}

}  // namespace ff::render
