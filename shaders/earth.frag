#version 330 core
// Day map lit by the Sun with a soft terminator: the day side follows Lambert's law, the
// transition to night spreads over about +-6 degrees of solar elevation (twilight). The night side
// keeps a cool ambient (as by moonlight), enough for the continents and the limb to read as the
// Earth, and shows the night map's city lights, which fade out across the twilight band. A thin
// blue rim suggests the atmosphere: bright on the lit limb, faint on the night limb.
// The limb is anti-aliased analytically: the distance of the pixel's view ray from the Earth's
// centre, against the unit radius and its change across one pixel, gives the pixel's coverage
// (the output alpha), so the horizon is smooth without multisampling.
in vec3 v_normal;
in vec3 v_from_eye;
in vec2 v_texcoord;

uniform sampler2D day_map;
uniform sampler2D night_map;
uniform float night_lights;  // 1: city lights on the night side, 0: none
uniform vec3 sun_direction;  // unit, inertial, from the Earth towards the Sun
uniform vec3 centre_from_eye;

out vec4 frag_colour;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(-v_from_eye);
  float sun = dot(n, sun_direction);
  float day = smoothstep(-0.1, 0.1, sun);
  float lambert = max(sun, 0.0);
  vec3 albedo = texture(day_map, v_texcoord).rgb;
  vec3 night_ambient = albedo * vec3(0.10, 0.12, 0.17);
  vec3 colour = mix(night_ambient, albedo * (0.3 + 0.9 * lambert), day);
  vec3 lights = texture(night_map, v_texcoord).rgb * vec3(1.0, 0.85, 0.6);
  colour += lights * (1.0 - smoothstep(-0.1, 0.02, sun)) * night_lights;
  float rim = pow(1.0 - max(dot(n, to_eye), 0.0), 4.0);
  colour += vec3(0.30, 0.55, 1.0) * rim * (0.12 + 0.5 * day);
  float ray_distance = length(cross(centre_from_eye, normalize(v_from_eye)));
  float coverage = clamp(0.5 + (1.0 - ray_distance) / max(fwidth(ray_distance), 1e-9), 0.0, 1.0);
  frag_colour = vec4(min(colour, vec3(1.0)), coverage);
}
