// Meshes: positions and normals from mesh frame M to world W, then to clip space D.

layout(location = 0) in vec3 a_p_MV;
layout(location = 1) in vec3 a_n_M;
layout(location = 2) in vec3 a_color_linear;  // only read when u_vertex_colors

uniform mat4 u_X_WM;  // pose of the mesh in the world (rigid, so its rotation turns normals)
uniform mat4 u_T_DW;  // world to clip: projection times view, composed in double on the CPU

out vec3 v_p_WV;
out vec3 v_n_W;
out vec3 v_color_linear;
out vec3 v_p_MV;  // the mesh's own frame, for patterns fixed to the surface (the knit)
out vec3 v_n_M;

void main() {
  vec4 p_WV = u_X_WM * vec4(a_p_MV, 1.0);
  v_p_WV = p_WV.xyz;
  v_n_W = mat3(u_X_WM) * a_n_M;
  v_color_linear = a_color_linear;
  v_p_MV = a_p_MV;
  v_n_M = a_n_M;
  gl_Position = u_T_DW * p_WV;
}
