// The vertical background gradient in linear light: the top row is exactly the top colour, the
// bottom row exactly the bottom colour. The sRGB framebuffer encodes it.

uniform vec3 u_top_linear;
uniform vec3 u_bottom_linear;
uniform float u_height_px;

layout(location = 0) out vec4 o_color;

void main() {
  o_color = vec4(BackgroundGradient(gl_FragCoord.y, u_height_px, u_bottom_linear, u_top_linear), 1.0);
}
