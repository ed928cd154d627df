// Over the opaque colour, in one full-screen pass: the ambient occlusion darkens it, then the
// weighted blended translucent layers (McGuire and Bavoil 2013) go over it. Blended with
// (ONE, SRC_ALPHA): colour = translucent + opaque * (occlusion * revealage).
//
// Drawn with multisampling off, so it is shaded once a pixel (llvmpipe shades every sample when
// it is on) and its result blends into each sample over that sample's own opaque colour. The
// translucent sums are averaged over the pixel's samples first: avg(accum) / avg(accum.a) is the
// pixel's weighted colour and 1 - avg(revealage) its coverage, so a layer over part of a pixel
// contributes exactly its share, as a per-sample composite would; they differ only where the
// layer's edge and an opaque edge cross in one pixel, and it shades a quarter of the fragments.

uniform bool u_oit;             // translucent sums to composite
uniform bool u_multisampled;    // read them from the multisample textures
uniform int u_samples;
uniform sampler2DMS u_accum_ms;  // sum of weighted premultiplied colour, weighted opacity
uniform sampler2DMS u_reveal_ms; // product of (1 - opacity)
uniform sampler2D u_accum;
uniform sampler2D u_reveal;
uniform bool u_ao;
uniform sampler2D u_ao_map;      // visibility 0..1 from ao_blur.frag, half size, bilinear

layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 color = vec3(0.0);
  float reveal = 1.0;
  if (u_oit) {
    vec4 accum = vec4(0.0);
    if (u_multisampled) {
      reveal = 0.0;
      for (int s = 0; s < u_samples; ++s) {
        accum += texelFetch(u_accum_ms, p, s);
        reveal += texelFetch(u_reveal_ms, p, s).r;
      }
      accum /= float(u_samples);
      reveal /= float(u_samples);
    } else {
      accum = texelFetch(u_accum, p, 0);
      reveal = texelFetch(u_reveal, p, 0).r;
    }
    color = accum.rgb / max(accum.a, 1e-6) * (1.0 - reveal);
  }
  float ao = u_ao ? texture(u_ao_map, gl_FragCoord.xy / vec2(2 * textureSize(u_ao_map, 0))).r : 1.0;
  if (reveal >= 1.0 && ao >= 1.0) discard;  // nothing to change here
  o_color = vec4(color, ao * reveal);
}
