// A full-screen triangle made from gl_VertexID alone (no vertex buffer).

void main() {
  vec2 p_D = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(p_D, 0.0, 1.0);
}
