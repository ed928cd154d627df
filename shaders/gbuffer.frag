// The opaque items' surface, for shaders/deferred.frag to shade once a pixel: the unit normal
// turned toward the eye and the material, packed (PackSurface, shaders/surface.glsl, which comes before this file).

in vec3 v_n_W;
in vec3 v_color_linear;

uniform vec3 u_base_color_linear;
uniform bool u_vertex_colors;  // the mesh's own per-vertex colours replace the base colour
uniform bool u_unlit;          // the base colour as it is: a false-colour map
uniform float u_metallic;
uniform float u_roughness;
uniform vec3 u_view_dir_W;     // unit view direction (camera -z) in W

layout(location = 0) out uvec4 o_surface;

void main() {
  // turned toward the viewer on back faces: parts may be open shells; a vertex without a normal
  // faces the eye
  vec3 n_W = -u_view_dir_W;
  if (dot(v_n_W, v_n_W) >= 1e-12) n_W = gl_FrontFacing ? normalize(v_n_W) : -normalize(v_n_W);
  o_surface = PackSurface(n_W, u_unlit, clamp(u_roughness, 0.045, 1.0),
                          u_vertex_colors ? v_color_linear : u_base_color_linear, u_metallic);
}
