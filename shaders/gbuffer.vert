// The opaque items' geometry pass: the normal (and, when the mesh has them, the colour) is all
// the fragments need; the position comes back from depth in shaders/deferred.frag. Fewer
// outputs than shaders/mesh.vert: llvmpipe sets up every output of every triangle on the
// calling thread, so they cost in proportion.

layout(location = 0) in vec3 a_p_MV;
layout(location = 1) in vec3 a_n_M;
layout(location = 2) in vec3 a_color_linear;  // only read when u_vertex_colors

uniform mat4 u_X_WM;  // pose of the mesh in the world (rigid, so its rotation turns normals)
uniform mat4 u_T_DW;  // world to clip: projection times view, composed in double on the CPU
uniform bool u_vertex_colors;

out vec3 v_n_W;
out vec3 v_color_linear;

void main() {
  v_n_W = mat3(u_X_WM) * a_n_M;
  v_color_linear = u_vertex_colors ? a_color_linear : vec3(0.0);
  gl_Position = u_T_DW * (u_X_WM * vec4(a_p_MV, 1.0));
}
