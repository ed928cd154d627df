// Feature lines (silhouettes, creases, open edges): world-space segments to clip space D.

layout(location = 0) in vec3 a_p_WV;

uniform mat4 u_T_DW;  // world to clip: projection times view, composed in double on the CPU

void main() {
  gl_Position = u_T_DW * vec4(a_p_WV, 1.0);
}
