// Lighting shared by the forward pass (shaders/mesh.frag, translucent items) and the deferred
// one (shaders/deferred.frag, opaque items): metallic/roughness shading in linear light, GGX
// distribution, height-correlated Smith visibility, Schlick Fresnel; directional lights (the first
// shadowed) plus a hemisphere ambient and an analytic sky for reflections.

const int kMaxLights = 8;

uniform vec3 u_p_WEye;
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
  float m = 1.0 - Saturate(cos_theta);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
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
  float below = 1.0 - Saturate(abs(d_W.z));
  float horizon = (below * below) * (below * below);
  vec3 sky = u_ambient_sky_linear * (1.0 + 1.8 * horizon);
  for (int i = 0; i < u_light_count; ++i) {
    float toward = Saturate(dot(d_W, u_l_W[i]));
    float toward2 = toward * toward;
    float toward4 = toward2 * toward2;
    sky += u_light_radiance[i] * (0.25 * toward4 * toward4);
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
// pixel_mm: the pixel's footprint on the surface when it is shaded once for the whole pixel (the
// deferred pass), else 0. Its point may lie up to about that far behind the surface (the feature
// lines' polygon offset pushed its depth back), so it is pushed out by twice it; and the taps
// spread over at least half of it either way, so that a shadow's edge is filtered over the pixel
// as the samples of a multisampled pixel shaded one by one would filter it.
float KeyLightVisibility(vec3 p_W, vec3 n_W, float n_dot_l, float pixel_mm) {
  float push_mm = u_shadow_texel_mm * (1.0 + 2.0 * (1.0 - n_dot_l)) + 2.0 * pixel_mm;
  vec4 p_S = u_T_SW * vec4(p_W + n_W * push_mm, 1.0);
  vec3 uvz = p_S.xyz / p_S.w * 0.5 + 0.5;
  if (any(lessThan(uvz, vec3(0.0))) || any(greaterThan(uvz, vec3(1.0)))) return 1.0;
  vec2 step_uv = max(1.0, 0.5 * pixel_mm / u_shadow_texel_mm) / vec2(textureSize(u_shadow_map, 0));
  float z = uvz.z - 1e-4;
  return 0.25 * (texture(u_shadow_map, vec3(uvz.xy + vec2(-1.0, -1.0) * step_uv, z)) +
                 texture(u_shadow_map, vec3(uvz.xy + vec2(1.0, -1.0) * step_uv, z)) +
                 texture(u_shadow_map, vec3(uvz.xy + vec2(-1.0, 1.0) * step_uv, z)) +
                 texture(u_shadow_map, vec3(uvz.xy + vec2(1.0, 1.0) * step_uv, z)));
}

// The lit colour of a surface point p_W with unit normal n_W (turned toward the eye), linear
// light before the tone map: the direct lights, the radiance scaled by pi so that intensity 1
// shows a white diffuse surface facing the light at its own colour, then the ambient (hemisphere
// for diffuse, the analytic sky for specular).
vec3 ShadeSurface(vec3 p_W, vec3 n_W, vec3 base, float metallic_in, float roughness_in, float pixel_mm) {
  vec3 v_W = normalize(u_p_WEye - p_W);
  float n_dot_v = max(dot(n_W, v_W), 1e-4);
  float metallic = Saturate(metallic_in);
  float roughness = clamp(roughness_in, 0.045, 1.0);
  float alpha = roughness * roughness;
  vec3 f0 = mix(vec3(0.04), base, metallic);
  vec3 diffuse_color = base * (1.0 - metallic);

  // llvmpipe runs both sides of a branch that varies across a block of pixels (it masks, it does
  // not jump), so the key light's shadow taps are taken once, outside the loop, and the loop
  // skips nothing: a light behind the surface adds zero
  float key_visible = u_shadow_enabled && u_light_count > 0
                          ? KeyLightVisibility(p_W, n_W, max(dot(n_W, u_l_W[0]), 0.0), pixel_mm)
                          : 1.0;
  vec3 color = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l_W = u_l_W[i];
    float n_dot_l = max(dot(n_W, l_W), 0.0);
    float visible = i == 0 ? key_visible : 1.0;
    vec3 h_W = normalize(l_W + v_W);
    float n_dot_h = Saturate(dot(n_W, h_W));
    vec3 fresnel = FresnelSchlick(f0, dot(v_W, h_W));
    vec3 specular = fresnel * DistributionGgx(n_dot_h, alpha) *
                    VisibilitySmithGgx(n_dot_v, n_dot_l, alpha);
    vec3 diffuse = (1.0 - fresnel) * diffuse_color / kPi;
    color += (diffuse + specular) * u_light_radiance[i] * (kPi * n_dot_l * visible);
  }

  vec2 env_brdf = EnvironmentBrdf(roughness, n_dot_v);
  vec3 specular_weight = f0 * env_brdf.x + env_brdf.y;
  vec3 r_W = reflect(-v_W, n_W);
  color += diffuse_color * (1.0 - specular_weight) * HemisphereAmbient(n_W);
  color += specular_weight * SkyRadiance(r_W, roughness);
  return color;
}
