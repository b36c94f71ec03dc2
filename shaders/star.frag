#version 330 core
// A soft disc: full brightness in the middle, falling smoothly to nothing a pixel past the radius.
in vec2 g_local_px;
flat in vec2 g_look;

out vec4 frag_colour;

void main() {
  float d = length(g_local_px);
  float fall = clamp((g_look.x + 1.0 - d) / (g_look.x + 1.0), 0.0, 1.0);
  float alpha = g_look.y * fall * fall;
  if (alpha <= 0.0) discard;
  frag_colour = vec4(0.92, 0.95, 1.0, alpha);
}
