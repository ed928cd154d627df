// Screen-space ambient occlusion at half resolution from the opaque depth (one sample a pixel,
// every other pixel read): the camera-frame
// point and its normal, reconstructed from depth, and eight taps on a spiral disc of a fixed
// world radius around it. A tap occludes when it stands above the point's tangent plane within
// the radius (the cosine form of Alchemy AO, McGuire et al. 2011; falloff as in SAO, 2012). The
// spiral turns by a fixed 4x4 pattern per pixel, which ao_blur.frag's 4x4 box removes:
// deterministic, no time seed. Writes (visibility, view depth mm) for the blur.

#ifdef MULTISAMPLED
uniform sampler2DMS u_depth;   // the scene's window depth 0..1, 1 = nothing drawn: sample 0 read
#define FULL_SIZE textureSize(u_depth)
#else
uniform sampler2D u_depth;     // window depth 0..1 at full resolution, 1 = nothing drawn
#define FULL_SIZE textureSize(u_depth, 0)
#endif
uniform vec4 u_projection;     // T_DC's (0,0), (1,1), (2,2), (2,3): NDC back to camera frame C
uniform vec2 u_size_px;        // this pass's (half) size; the depth is twice it
uniform float u_radius_mm;     // world radius of the occluding neighbourhood
uniform float u_px_per_mm;     // screen pixels per mm at view depth 1 mm (perspective) or at any
uniform bool u_orthographic;   // depth (orthographic)
uniform float u_strength;

layout(location = 0) out vec2 o_ao_depth;

const int kTaps = 8;
const float kTurns = 3.0;  // spiral turns over the taps (7 is SAO's for 9; 3 spreads 8 well)
const float kBias = 0.12;  // cosine below which a tap does not occlude: tessellation, flat floors

// the camera-frame point at this pass's pixel p (the full-resolution pixel 2p + (0.5, 0.5))
vec3 PositionAt(ivec2 p) {
  ivec2 full = FULL_SIZE;
  ivec2 q = clamp(2 * p, ivec2(0), full - 1);
  float depth = texelFetch(u_depth, q, 0).r;
  vec2 ndc = (vec2(q) + 0.5) / vec2(full) * 2.0 - 1.0;
  float ndc_z = depth * 2.0 - 1.0;
  if (u_orthographic) {
    return vec3(ndc.x / u_projection.x, ndc.y / u_projection.y, (ndc_z - u_projection.w) / u_projection.z);
  }
  float z_C = -u_projection.w / (ndc_z + u_projection.z);
  return vec3(ndc * (-z_C) / u_projection.xy, z_C);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_depth, 2 * p, 0).r;
  if (depth >= 1.0) {
    o_ao_depth = vec2(1.0, 1e30);
    return;
  }
  vec3 p_C = PositionAt(p);
  float z_mm = -p_C.z;
  float radius_px = u_radius_mm * u_px_per_mm / (u_orthographic ? 1.0 : max(z_mm, 1e-3));
  if (radius_px < 1.5) {  // the neighbourhood is within a pixel: nothing to see
    o_ao_depth = vec2(1.0, z_mm);
    return;
  }
  radius_px = min(radius_px, 24.0);  // bound the taps' spread (and cache misses) close up

  // normal from the neighbours on the side nearer in depth, so edges do not bend it
  vec3 x_plus = PositionAt(p + ivec2(1, 0)) - p_C, x_minus = p_C - PositionAt(p - ivec2(1, 0));
  vec3 y_plus = PositionAt(p + ivec2(0, 1)) - p_C, y_minus = p_C - PositionAt(p - ivec2(0, 1));
  // (at the picture's border one side is the point itself: take the other)
  ivec2 last = ivec2(u_size_px) - 1;
  vec3 dx = (abs(x_plus.z) < abs(x_minus.z) && p.x < last.x) || p.x == 0 ? x_plus : x_minus;
  vec3 dy = (abs(y_plus.z) < abs(y_minus.z) && p.y < last.y) || p.y == 0 ? y_plus : y_minus;
  vec3 n_C = cross(dx, dy);
  if (dot(n_C, n_C) < 1e-12) {
    o_ao_depth = vec2(1.0, z_mm);
    return;
  }
  n_C = normalize(n_C);
  vec3 to_eye = u_orthographic ? vec3(0.0, 0.0, 1.0) : -p_C;
  if (dot(n_C, to_eye) < 0.0) n_C = -n_C;

  // the spiral's start angle: a 4x4 ordered pattern (Bayer), fixed per pixel
  const float kBayer[16] = float[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
  float phase = kBayer[(p.y & 3) * 4 + (p.x & 3)] * (2.0 * kPi / 16.0);
  float radius2 = u_radius_mm * u_radius_mm;
  float occlusion = 0.0;
  for (int i = 0; i < kTaps; ++i) {
    float t = (float(i) + 0.5) / float(kTaps);
    float angle = t * (kTurns * 2.0 * kPi) + phase;
    vec2 offset = (t * radius_px) * vec2(cos(angle), sin(angle));
    vec3 v = PositionAt(p + ivec2(round(offset))) - p_C;
    float vv = dot(v, v);
    float cosine = dot(v, n_C) * inversesqrt(vv + 1e-6);
    float falloff = max(1.0 - vv / radius2, 0.0);
    occlusion += max(cosine - kBias, 0.0) * falloff;
  }
  o_ao_depth = vec2(max(1.0 - u_strength * occlusion / float(kTaps), 0.0), z_mm);
}
