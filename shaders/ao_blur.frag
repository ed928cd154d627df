// The occlusion's 4x4 box blur, depth-aware: exactly the period of ao.frag's spiral pattern, so
// flat regions come out smooth; taps at another depth (the background, a part in front) are
// left out, so no halo crosses a silhouette.

uniform sampler2D u_ao_depth;  // (visibility, view depth mm) from ao.frag
uniform float u_tolerance_mm;  // depth difference at which a tap's weight has fallen to half

layout(location = 0) out float o_ao;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_ao_depth, 0) - 1;
  vec2 centre = texelFetch(u_ao_depth, p, 0).rg;
  if (centre.y > 1e29) {  // background
    o_ao = 1.0;
    return;
  }
  float tolerance = max(u_tolerance_mm, 0.01 * centre.y);
  float sum = 0.0, weight = 0.0;
  for (int dy = -2; dy <= 1; ++dy) {
    for (int dx = -2; dx <= 1; ++dx) {
      vec2 tap = texelFetch(u_ao_depth, clamp(p + ivec2(dx, dy), ivec2(0), last), 0).rg;
      float r = (tap.y - centre.y) / tolerance;
      float w = 1.0 / (1.0 + r * r);
      sum += w * tap.x;
      weight += w;
    }
  }
  o_ao = sum / weight;
}
