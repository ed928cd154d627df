// Over the opaque colour (the ambient occlusion already in it: shaders/deferred.frag), in one
// full-screen pass, the weighted blended translucent layers (McGuire and Bavoil 2013). Blended
// with (ONE, SRC_ALPHA): colour = translucent + opaque * revealage.
//
// Drawn with multisampling off, so it is shaded once a pixel (llvmpipe shades every sample when
// it is on) and its result blends into each sample over that sample's own opaque colour. The
// translucent sums are averaged over the pixel's samples first: avg(accum) / avg(accum.a) is the
// pixel's weighted colour and 1 - avg(revealage) its coverage, so a layer over part of a pixel
// contributes exactly its share, as a per-sample composite would; they differ only where the
// layer's edge and an opaque edge cross in one pixel, and it shades a quarter of the fragments.

uniform bool u_multisampled;    // read them from the multisample textures
uniform int u_samples;
uniform sampler2DMS u_accum_ms;  // sum of weighted premultiplied colour, weighted opacity
uniform sampler2DMS u_reveal_ms; // product of (1 - opacity)
uniform sampler2D u_accum;
uniform sampler2D u_reveal;

layout(location = 0) out vec4 o_color;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 accum = vec4(0.0);
  float reveal = 0.0;
  if (u_multisampled) {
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
  if (reveal >= 1.0) discard;  // nothing translucent here
  o_color = vec4(accum.rgb / max(accum.a, 1e-6) * (1.0 - reveal), reveal);
}
