#pragma once
// 2D quads in frame pixels (top-down), textured from the font atlas: glyphs sample its coverage,
// solid rectangles sample its white texel (see TextRenderer::white_uv), so panels and labels
// share one shader and keep their drawing order within a batch (shaders/label.*).
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <vector>

#include "render/gpu_mesh.hpp"
#include "render/palette.hpp"
#include "render/shader_program.hpp"

namespace ff::render {

class LabelBatch {
 public:
  explicit LabelBatch(const GlApi& gl) : mesh_(gl, {2, 2, 4}) {}

  void clear() { vertices_.clear(); }
  // The quad (x0, y0)-(x1, y1) in pixels with texture coordinates (u0, v0)-(u1, v1).
  void add_quad(glm::vec2 p0, glm::vec2 p1, glm::vec2 uv0, glm::vec2 uv1, const Colour& colour);
  // A solid rectangle; white_uv is the atlas' white texel.
  void add_rect(glm::vec2 p0, glm::vec2 p1, glm::vec2 white_uv, const Colour& colour) {
    add_quad(p0, p1, white_uv, white_uv, colour);
  }

  // projection maps frame pixels to clip space; atlas is the font atlas texture.
  void draw(const ShaderProgram& program, const glm::mat4& projection, GLuint atlas);

 private:
  GpuMesh mesh_;
  std::vector<float> vertices_;
};

}  // namespace ff::render
