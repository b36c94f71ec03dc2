#include "render/shader_program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace ff::render {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read shader file " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

GLuint compile(const GlApi& gl, GLenum stage, const std::filesystem::path& path) {
  const std::string source = read_text(path);
  const GLuint shader = gl.CreateShader(stage);
  const char* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error("shader file " + path.string() + " does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlApi& gl, const std::filesystem::path& shader_dir, const std::string& name,
                             ShaderStages stages)
    : gl_(gl), name_(name) {
  struct Stage {
    GLenum type;
    const char* suffix;
  };
  std::vector<Stage> wanted = {{GL_VERTEX_SHADER, ".vert"}, {GL_FRAGMENT_SHADER, ".frag"}};
  if (stages == ShaderStages::vertex_geometry_fragment)
    wanted.insert(wanted.begin() + 1, {GL_GEOMETRY_SHADER, ".geom"});
  std::vector<GLuint> shaders;
  const auto delete_shaders = [&] {
    for (GLuint s : shaders) gl.DeleteShader(s);
  };
  try {
    for (const Stage& stage : wanted) shaders.push_back(compile(gl, stage.type, shader_dir / (name + stage.suffix)));
  } catch (...) {
    delete_shaders();
    throw;
  }
  program_ = gl.CreateProgram();
  for (GLuint s : shaders) gl.AttachShader(program_, s);
  gl.LinkProgram(program_);
  delete_shaders();  // the program keeps what it needs
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    gl.GetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(program_);
    throw std::runtime_error("shader program " + (shader_dir / name).string() + " does not link: " + log.data());
  }
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(program_); }

GLint ShaderProgram::uniform(const char* name) const {
  const GLint location = gl_.GetUniformLocation(program_, name);
  if (location < 0) throw std::runtime_error("shader program " + name_ + " has no uniform " + name);
  return location;
}

void ShaderProgram::use_with_view(const glm::mat4& view_projection, glm::vec2 viewport_px) const {
  use();
  gl_.UniformMatrix4fv(uniform("view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  gl_.Uniform2f(uniform("viewport_px"), viewport_px.x, viewport_px.y);
}

}  // namespace ff::render
