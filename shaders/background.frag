// The vertical background gradient in linear light: the top row is exactly the top colour, the
// bottom row exactly the bottom colour. The sRGB framebuffer encodes it.

uniform vec3 u_top_linear;
uniform vec3 u_bottom_linear;
uniform float u_height_px;

layout(location = 0) out vec4 o_color;

void main() {
  // gl_FragCoord.y is 0.5 at the bottom row's centre, u_height_px - 0.5 at the top row's
  float t = Saturate((gl_FragCoord.y - 0.5) / max(u_height_px - 1.0, 1.0));
  o_color = vec4(mix(u_bottom_linear, u_top_linear, t), 1.0);
}
