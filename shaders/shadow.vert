// Depth-only pass from the key light: mesh frame M to the shadow map's clip space S.

layout(location = 0) in vec3 a_p_MV;

uniform mat4 u_X_WM;
uniform mat4 u_T_SW;

void main() {
  gl_Position = u_T_SW * (u_X_WM * vec4(a_p_MV, 1.0));
}
