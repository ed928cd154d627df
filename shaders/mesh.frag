// The forward pass, for translucent items: shaders/lighting.glsl's shading (it comes before this
// file), the knit's weave, and weighted blended OIT accumulating the result (see OitWeight).
// Opaque items go through shaders/gbuffer.frag and shaders/deferred.frag instead.

in vec3 v_p_WV;
in vec3 v_n_W;
in vec3 v_color_linear;
in vec3 v_p_MV;
in vec3 v_n_M;

uniform vec3 u_base_color_linear;
uniform bool u_vertex_colors;  // the mesh's own per-vertex colours replace the base colour
uniform float u_opacity;       // < 1: blended, premultiplied, over what is already drawn
uniform bool u_unlit;          // the base colour as it is: a false-colour map
uniform float u_knit_pitch_mm; // > 0: a knit's weave modulates the opacity close up
uniform float u_metallic;
uniform float u_roughness;

// weighted blended order-independent transparency (McGuire and Bavoil 2013): translucent
// fragments add weighted premultiplied colour into o_color and multiply the revealage by
// (1 - opacity) through o_reveal; the composite pass divides and blends over the opaque colour
uniform bool u_oit;
uniform vec3 u_view_dir_W;  // unit view direction (camera -z) in W
uniform vec2 u_oit_depth_mm;    // nearest and farthest view depth of the translucent items

layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_reveal;

// The OIT weight of a fragment at view depth z_mm with this opacity. Our translucent items are
// the knit's gores, which overlap as the dish turns: what matters is that a nearer layer counts
// more than one behind it, over the depth range the translucent items really span (a 2.4 m dish
// seen from a few metres: 1 to 2.5 m of depth, whatever the distance). So depth is normalised
// to that range (from the items' bounds, on the CPU) and the weight falls as the cube of it from
// 100 at the nearest to 1 at the farthest: two gold layers half the range apart weigh 7.5 : 1, near
// the 3.3 : 1 that "over" gives layers of opacity 0.7, and the range bounds the sums well inside
// half floats (McGuire and Bavoil's eq. 10 uses (1 - z_ndc)^3 the same way, but our perspective
// depth between near and far planes well apart would spread it over the whole frustum).
float OitWeight(float z_mm, float opacity) {
  float span = max(u_oit_depth_mm.y - u_oit_depth_mm.x, 1e-3);
  float d = Saturate((z_mm - u_oit_depth_mm.x) / span);
  float near = 1.0 - d;
  return opacity * (1.0 + 99.0 * near * near * near);
}

// The knit's wire coverage (0..1) at uv, in loop pitches: wales of elliptical loops along v, each
// loop reaching into the next so that they interlock, alternate wales half a loop apart (a tricot
// seen from its face). Edges are filtered over fw pitches (one pixel). Mean coverage
// kKnitCoverage, measured by sampling the pattern (the filtered edges keep the mean).
const float kKnitCoverage = 0.57;
float KnitWire(vec2 uv, float fw) {
  const vec2 kRadii = vec2(0.40, 0.62);
  const float kHalfWire = 0.10;
  float column = floor(uv.x);
  float offset = 0.5 * mod(column, 2.0);
  float wire = 0.0;
  for (int dj = -1; dj <= 1; ++dj) {
    vec2 q = uv - vec2(column + 0.5, floor(uv.y - offset) + float(dj) + 0.5 + offset);
    // approximate distance to the ellipse (Quilez): k0 (k0 - 1) / k1
    float k0 = length(q / kRadii);
    float k1 = max(length(q / (kRadii * kRadii)), 1e-6);
    float d = abs(k0 * (k0 - 1.0) / k1);
    wire = max(wire, 1.0 - smoothstep(kHalfWire - fw, kHalfWire + fw, d));
  }
  return wire;
}

// The knit's opacity at this fragment, mean `opacity`: wires opaque (or as opaque as the mean
// allows), the loops' holes see-through enough to keep the mean. Projected on the mesh frame's
// three planes, blended by the normal (triplanar: the gores have no UVs, and pleated gores stand
// steep), each plane's pattern fading to the mean as a pixel grows past a quarter of a pitch, so
// that at design-review distances the knit is uniform and shows no moire.
float KnitOpacity(float opacity) {
  // derivatives first, in uniform control flow
  vec3 p = v_p_MV / u_knit_pitch_mm;
  vec3 fw3 = abs(dFdx(p)) + abs(dFdy(p));
  vec3 b = abs(normalize(v_n_M + vec3(1e-6)));
  b = b * b * b * b;
  b /= b.x + b.y + b.z;
  // footprint in pitches of each projection: (y, z), (x, z), (x, y)
  vec3 fw = vec3(max(fw3.y, fw3.z), max(fw3.x, fw3.z), max(fw3.x, fw3.y));
  vec3 fade = smoothstep(0.25, 0.5, fw);
  float shown = dot(b, 1.0 - fade);  // how much pattern this fragment shows
  if (shown <= 0.0) return opacity;
  float wire_opacity = min(1.0, opacity / kKnitCoverage);
  float hole_opacity = max(0.0, (opacity - kKnitCoverage * wire_opacity) / (1.0 - kKnitCoverage));
  float coverage = kKnitCoverage;  // the mean, where a plane's pattern has faded out
  vec3 c = vec3(kKnitCoverage);
  // the projections whose pattern still shows, listed, then drawn in a loop: llvmpipe runs both
  // sides of a branch that varies across a block of pixels, but leaves a loop when no pixel of the
  // block goes on, so where the weave has faded out (any view of the whole dish) no wire is traced
  ivec3 shows = ivec3(0);
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    if (b[k] * (1.0 - fade[k]) > 0.0) shows[count++] = k;
  }
  for (int i = 0; i < count; ++i) {
    int k = shows[i];
    vec2 uv = k == 0 ? p.yz : (k == 1 ? p.xz : p.xy);
    c[k] = mix(KnitWire(uv, fw[k]), kKnitCoverage, fade[k]);
  }
  coverage = dot(b, c);
  return mix(hole_opacity, wire_opacity, coverage);
}

void main() {
  // shading normal, turned toward the viewer on back faces: parts may be open shells
  vec3 n_W = v_n_W;
  if (dot(n_W, n_W) < 1e-12) n_W = cross(dFdx(v_p_WV), dFdy(v_p_WV));
  n_W = normalize(n_W);
  if (!gl_FrontFacing) n_W = -n_W;

  vec3 base = u_vertex_colors ? v_color_linear : u_base_color_linear;
  vec3 color = u_unlit ? base : ShadeSurface(v_p_WV, n_W, base, u_metallic, u_roughness, 0.0);

  float opacity = Saturate(u_opacity);
  if (u_knit_pitch_mm > 0.0 && opacity < 1.0) opacity = KnitOpacity(opacity);
  vec4 premultiplied = vec4((u_unlit ? color : ToneMap(color)) * opacity, opacity);
  if (u_oit) {
    o_color = premultiplied * OitWeight(dot(v_p_WV - u_p_WEye, u_view_dir_W), opacity);
    o_reveal = opacity;
  } else {
    o_color = premultiplied;
    o_reveal = 0.0;
  }
}
