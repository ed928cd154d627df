// Metallic/roughness shading in linear light: GGX distribution, height-correlated Smith
// visibility, Schlick Fresnel; directional lights (the first shadowed) plus a hemisphere ambient
// and an analytic sky for reflections. The sRGB framebuffer encodes the result, or, for
// translucent items, weighted blended OIT accumulates it (see OitWeight).

const int kMaxLights = 8;

in vec3 v_p_WV;
in vec3 v_n_W;
in vec3 v_color_linear;
in vec3 v_p_MV;
in vec3 v_n_M;

uniform vec3 u_p_WEye;
uniform vec3 u_base_color_linear;
uniform bool u_vertex_colors;  // the mesh's own per-vertex colours replace the base colour
uniform float u_opacity;       // < 1: blended, premultiplied, over what is already drawn
uniform bool u_unlit;          // the base colour as it is: a false-colour map
uniform float u_knit_pitch_mm; // > 0: a knit's weave modulates the opacity close up
uniform float u_metallic;
uniform float u_roughness;

uniform int u_light_count;
uniform vec3 u_l_W[kMaxLights];               // unit direction toward each light
uniform vec3 u_light_radiance[kMaxLights];    // colour times intensity
uniform vec3 u_ambient_sky_linear;            // hemisphere radiance from +z
uniform vec3 u_ambient_ground_linear;         // and from -z
uniform vec3 u_env_floor_linear;              // the floor as reflections see it: ground plus
                                              // the lights' bounce off it (set on the CPU)

uniform bool u_shadow_enabled;
uniform sampler2DShadow u_shadow_map;  // depth from the first light, compare mode on
uniform mat4 u_T_SW;                   // world to the shadow map's clip space
uniform float u_shadow_texel_mm;       // one shadow-map texel, in world millimetres

// weighted blended order-independent transparency (McGuire and Bavoil 2013): translucent
// fragments add weighted premultiplied colour into o_color and multiply the revealage by
// (1 - opacity) through o_reveal; the composite pass divides and blends over the opaque colour
uniform bool u_oit;
uniform vec3 u_view_dir_W;  // unit view direction (camera -z) in W
uniform vec2 u_oit_depth_mm;    // nearest and farthest view depth of the translucent items

layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_reveal;

float DistributionGgx(float n_dot_h, float alpha) {
  float alpha2 = alpha * alpha;
  float d = n_dot_h * n_dot_h * (alpha2 - 1.0) + 1.0;
  return alpha2 / (kPi * d * d);
}

// Smith's height-correlated masking-shadowing, folded with the 1 / (4 n.l n.v) denominator
float VisibilitySmithGgx(float n_dot_v, float n_dot_l, float alpha) {
  float alpha2 = alpha * alpha;
  float g_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - alpha2) + alpha2);
  float g_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - alpha2) + alpha2);
  return 0.5 / max(g_v + g_l, 1e-6);
}

vec3 FresnelSchlick(vec3 f0, float cos_theta) {
  return f0 + (1.0 - f0) * pow(1.0 - Saturate(cos_theta), 5.0);
}

// cosine-weighted average of the two hemispheres seen by a surface with normal n_W
vec3 HemisphereAmbient(vec3 n_W) {
  return mix(u_ambient_ground_linear, u_ambient_sky_linear, 0.5 + 0.5 * n_W.z);
}

// What a mirror sees along d_W, an analytic stand-in for an environment map: a lit floor
// below, the sky above brightening toward the horizon, and a broad glow around each light.
// Without it metals would reflect only the dim ambient and read as black shapes.
vec3 SkyRadiance(vec3 d_W, float roughness) {
  float width = 0.02 + 0.6 * roughness * roughness;
  float above = smoothstep(-width, width, d_W.z);
  float horizon = pow(1.0 - Saturate(abs(d_W.z)), 4.0);
  vec3 sky = u_ambient_sky_linear * (1.0 + 1.8 * horizon);
  for (int i = 0; i < u_light_count; ++i) {
    float toward = Saturate(dot(d_W, u_l_W[i]));
    sky += u_light_radiance[i] * (0.25 * pow(toward, 8.0));
  }
  vec3 floor_radiance = u_env_floor_linear * (1.0 + 0.4 * horizon);
  vec3 sharp = mix(floor_radiance, sky, above);
  // rough surfaces see a blurred environment: toward the hemisphere average around d_W
  vec3 blurred = mix(u_env_floor_linear, u_ambient_sky_linear, 0.5 + 0.5 * d_W.z);
  return mix(sharp, blurred, roughness * roughness);
}

// The split-sum specular integral's scale and bias, fitted analytically (Karis 2014, mobile)
vec2 EnvironmentBrdf(float roughness, float n_dot_v) {
  const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = roughness * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * n_dot_v)) * r.x + r.y;
  return vec2(-1.04, 1.04) * a004 + r.zw;
}

// Fraction of the key light reaching p_W: four taps of the hardware 2x2 compare filter, one texel
// diagonally either way, so edges are soft over about four texels. (Nine taps 1.5 texels apart
// cost about a third of the shading under 4x MSAA, where llvmpipe shades every sample, and looked
// the same.) The point is pushed along the normal, more at grazing light, to keep acne off lit
// faces without a large depth bias.
float KeyLightVisibility(vec3 p_W, vec3 n_W, float n_dot_l) {
  float push_mm = u_shadow_texel_mm * (1.0 + 2.0 * (1.0 - n_dot_l));
  vec4 p_S = u_T_SW * vec4(p_W + n_W * push_mm, 1.0);
  vec3 uvz = p_S.xyz / p_S.w * 0.5 + 0.5;
  if (any(lessThan(uvz, vec3(0.0))) || any(greaterThan(uvz, vec3(1.0)))) return 1.0;
  vec2 step_uv = 1.0 / vec2(textureSize(u_shadow_map, 0));
  float z = uvz.z - 1e-4;
  return 0.25 * (texture(u_shadow_map, vec3(uvz.xy + vec2(-1.0, -1.0) * step_uv, z)) +
                 texture(u_shadow_map, vec3(uvz.xy + vec2(1.0, -1.0) * step_uv, z)) +
                 texture(u_shadow_map, vec3(uvz.xy + vec2(-1.0, 1.0) * step_uv, z)) +
                 texture(u_shadow_map, vec3(uvz.xy + vec2(1.0, 1.0) * step_uv, z)));
}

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
  if (b.x * (1.0 - fade.x) > 0.0) c.x = mix(KnitWire(p.yz, fw.x), kKnitCoverage, fade.x);
  if (b.y * (1.0 - fade.y) > 0.0) c.y = mix(KnitWire(p.xz, fw.y), kKnitCoverage, fade.y);
  if (b.z * (1.0 - fade.z) > 0.0) c.z = mix(KnitWire(p.xy, fw.z), kKnitCoverage, fade.z);
  coverage = dot(b, c);
  return mix(hole_opacity, wire_opacity, coverage);
}

void main() {
  // shading normal, turned toward the viewer on back faces: parts may be open shells
  vec3 n_W = v_n_W;
  if (dot(n_W, n_W) < 1e-12) n_W = cross(dFdx(v_p_WV), dFdy(v_p_WV));
  n_W = normalize(n_W);
  if (!gl_FrontFacing) n_W = -n_W;

  vec3 v_W = normalize(u_p_WEye - v_p_WV);
  float n_dot_v = max(dot(n_W, v_W), 1e-4);

  vec3 base = u_vertex_colors ? v_color_linear : u_base_color_linear;
  float metallic = Saturate(u_metallic);
  float roughness = clamp(u_roughness, 0.045, 1.0);
  float alpha = roughness * roughness;
  vec3 f0 = mix(vec3(0.04), base, metallic);
  vec3 diffuse_color = base * (1.0 - metallic);

  // direct light; the radiance is scaled by pi so that intensity 1 shows a white diffuse
  // surface facing the light at its own colour
  vec3 color = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l_W = u_l_W[i];
    float n_dot_l = dot(n_W, l_W);
    if (n_dot_l <= 0.0) continue;
    float visible = 1.0;
    if (i == 0 && u_shadow_enabled) visible = KeyLightVisibility(v_p_WV, n_W, n_dot_l);
    if (visible <= 0.0) continue;
    vec3 h_W = normalize(l_W + v_W);
    float n_dot_h = Saturate(dot(n_W, h_W));
    vec3 fresnel = FresnelSchlick(f0, dot(v_W, h_W));
    vec3 specular = fresnel * DistributionGgx(n_dot_h, alpha) *
                    VisibilitySmithGgx(n_dot_v, n_dot_l, alpha);
    vec3 diffuse = (1.0 - fresnel) * diffuse_color / kPi;
    color += (diffuse + specular) * u_light_radiance[i] * (kPi * n_dot_l * visible);
  }

  // ambient: hemisphere for diffuse, the analytic sky for specular
  vec2 env_brdf = EnvironmentBrdf(roughness, n_dot_v);
  vec3 specular_weight = f0 * env_brdf.x + env_brdf.y;
  vec3 r_W = reflect(-v_W, n_W);
  color += diffuse_color * (1.0 - specular_weight) * HemisphereAmbient(n_W);
  color += specular_weight * SkyRadiance(r_W, roughness);

  float opacity = Saturate(u_opacity);
  if (u_knit_pitch_mm > 0.0 && opacity < 1.0) opacity = KnitOpacity(opacity);
  if (u_unlit) color = base;
  vec4 premultiplied = vec4((u_unlit ? color : ToneMap(color)) * opacity, opacity);
  if (u_oit) {
    o_color = premultiplied * OitWeight(dot(v_p_WV - u_p_WEye, u_view_dir_W), opacity);
    o_reveal = opacity;
  } else {
    o_color = premultiplied;
    o_reveal = 0.0;
  }
}
