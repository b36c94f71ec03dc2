#version 330 core
layout(location = 0) in vec2 position_px;  // frame pixels, top-down
layout(location = 1) in vec2 texcoord;
layout(location = 2) in vec4 colour;

uniform mat4 projection;

out vec2 v_texcoord;
out vec4 v_colour;

void main() {
  v_texcoord = texcoord;
  v_colour = colour;
  gl_Position = projection * vec4(position_px, 0.0, 1.0);
}
