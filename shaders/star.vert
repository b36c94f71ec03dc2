#version 330 core
// A star at infinity: its direction turned and projected without the camera's translation, on
// the far plane.
layout(location = 0) in vec3 direction;
layout(location = 1) in vec2 look;  // disc radius (px at 720 lines), peak brightness

uniform mat4 view_projection;

out vec2 v_look;

void main() {
  v_look = look;
  vec4 c = view_projection * vec4(direction, 0.0);
  gl_Position = vec4(c.xy, 0.999999 * c.w, c.w);
}
