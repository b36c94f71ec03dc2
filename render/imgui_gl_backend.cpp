#include "render/imgui_gl_backend.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace ff::render {

namespace {

// Column-major orthographic projection of frame pixels (x right, y down from `origin`) to clip space.
void pixel_projection(const ImVec2& origin, const ImVec2& size, float out[16]) {
  const float l = origin.x, r = origin.x + size.x, t = origin.y, b = origin.y + size.y;
  const float m[16] = {2.0f / (r - l),
                       0.0f,
                       0.0f,
                       0.0f,  //
                       0.0f,
                       2.0f / (t - b),
                       0.0f,
                       0.0f,  //
                       0.0f,
                       0.0f,
                       -1.0f,
                       0.0f,  //
                       (r + l) / (l - r),
                       (t + b) / (b - t),
                       0.0f,
                       1.0f};
  std::copy(m, m + 16, out);
}

constexpr GLenum kIndexType = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;

}  // namespace

ImGuiGlBackend::ImGuiGlBackend(const GlApi& gl, const std::filesystem::path& shader_dir, ImFontAtlas& fonts)
    : gl_(gl), program_(gl, shader_dir, "imgui") {
  projection_location_ = program_.uniform("projection");
  atlas_location_ = program_.uniform("atlas");

  gl.GenVertexArrays(1, &vao_);
  gl.GenBuffers(1, &vbo_);
  gl.GenBuffers(1, &ibo_);
  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);  // recorded in the vertex array
  const auto stride = static_cast<GLsizei>(sizeof(ImDrawVert));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(ImDrawVert, pos)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(ImDrawVert, uv)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                         reinterpret_cast<const void*>(offsetof(ImDrawVert, col)));
  gl.BindVertexArray(0);

  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  fonts.GetTexDataAsRGBA32(&pixels, &width, &height);
  gl.GenTextures(1, &font_texture_);
  gl.BindTexture(GL_TEXTURE_2D, font_texture_);
  // Linear filtering: glyphs are placed at whole pixels, and ImGui's anti-aliased lines sample
  // the atlas' baked line texels between texel centres.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  fonts.SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(font_texture_)));
  fonts.ClearTexData();  // the pixels live in the texture now
  check_gl_error(gl, "creating the ImGui backend");
}

ImGuiGlBackend::~ImGuiGlBackend() {
  gl_.DeleteTextures(1, &font_texture_);
  gl_.DeleteVertexArrays(1, &vao_);
  const GLuint buffers[] = {vbo_, ibo_};
  gl_.DeleteBuffers(2, buffers);
}

void ImGuiGlBackend::render(const ImDrawData& data, int width, int height) {
  gl_.Viewport(0, 0, width, height);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_SCISSOR_TEST);
  program_.use();
  float projection[16];
  pixel_projection(data.DisplayPos, data.DisplaySize, projection);
  gl_.UniformMatrix4fv(projection_location_, 1, GL_FALSE, projection);
  gl_.Uniform1i(atlas_location_, 0);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindVertexArray(vao_);

  const ImVec2 origin = data.DisplayPos;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.VtxBuffer.Size) * sizeof(ImDrawVert),
                   list.VtxBuffer.Data, GL_STREAM_DRAW);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.IdxBuffer.Size) * sizeof(ImDrawIdx),
                   list.IdxBuffer.Data, GL_STREAM_DRAW);
    // The overlay adds no draw callbacks (ImDrawCmd::UserCallback) and, without
    // ImGuiBackendFlags_RendererHasVtxOffset, ImGui keeps every VtxOffset at 0.
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      // The clip rectangle in frame pixels, clamped to the frame; GL's scissor counts rows bottom-up.
      const int x0 = std::max(0, static_cast<int>(cmd.ClipRect.x - origin.x));
      const int y0 = std::max(0, static_cast<int>(cmd.ClipRect.y - origin.y));
      const int x1 = std::min(width, static_cast<int>(cmd.ClipRect.z - origin.x));
      const int y1 = std::min(height, static_cast<int>(cmd.ClipRect.w - origin.y));
      if (x1 <= x0 || y1 <= y0 || cmd.ElemCount == 0) continue;
      gl_.Scissor(x0, height - y1, x1 - x0, y1 - y0);
      gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
      gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), kIndexType,
                       reinterpret_cast<const void*>(static_cast<std::uintptr_t>(cmd.IdxOffset) * sizeof(ImDrawIdx)));
    }
  }

  gl_.BindVertexArray(0);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  gl_.UseProgram(0);
  gl_.Disable(GL_SCISSOR_TEST);
  check_gl_error(gl_, "drawing the ImGui overlay");
}

}  // namespace ff::render
