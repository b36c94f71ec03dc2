#version 330 core
// Glyph coverage (or the atlas' white texel for solid rectangles) times the vertex colour.
in vec2 v_texcoord;
in vec4 v_colour;

uniform sampler2D atlas;

out vec4 frag_colour;

void main() {
  frag_colour = vec4(v_colour.rgb, v_colour.a * texture(atlas, v_texcoord).r);
}
