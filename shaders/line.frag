// Feature lines in one colour, linear light (the sRGB framebuffer encodes it).

uniform vec3 u_color_linear;

layout(location = 0) out vec4 o_color;

void main() {
  o_color = vec4(u_color_linear, 1.0);
}
