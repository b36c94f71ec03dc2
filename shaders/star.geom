#version 330 core
// Turns a star into a square round its disc; stars behind the camera are dropped.
layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

in vec2 v_look[];

uniform vec2 viewport_px;
uniform float scale;

out vec2 g_local_px;
flat out vec2 g_look;  // radius in pixels of this frame, brightness

void main() {
  vec4 c = gl_in[0].gl_Position;
  if (c.w <= 0.0) return;
  float radius = v_look[0].x * scale;
  float extent = radius + 1.5;
  vec2 to_clip = c.w / (0.5 * viewport_px);
  for (int i = 0; i < 4; ++i) {
    vec2 corner = vec2((i & 1) == 0 ? -1.0 : 1.0, (i & 2) == 0 ? -1.0 : 1.0) * extent;
    g_local_px = corner;
    g_look = vec2(radius, v_look[0].y);
    gl_Position = vec4(c.xy + corner * to_clip, c.z, c.w);
    EmitVertex();
  }
  EndPrimitive();
}
