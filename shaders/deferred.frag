// The opaque items shaded once a pixel from shaders/gbuffer.frag's surfaces (after
// shaders/surface.glsl and shaders/lighting.glsl, and shaders/multisampled.glsl when the scene is
// multisampled), in one full-screen pass drawn with multisampling off, so that its colour goes
// into every sample of the pixel. Where the pixel's samples show one surface (the same material,
// normals and depth alike) it is shaded once, at sample 0; where they differ (an edge, a
// silhouette, the background behind) each sample is shaded (a background sample takes the
// gradient) and the pixel is their mean in linear light, which is what the colour buffer's
// resolve would have made of per-sample shading. A pixel with no surface in any sample keeps the
// background. The ambient occlusion, when on, darkens the result.

// gbuffer.frag's packed surface and the scene's window depth, per sample or per pixel
#ifdef MULTISAMPLED
uniform int u_samples;
uniform usampler2DMS u_surface;
uniform sampler2DMS u_depth;
#else
uniform usampler2D u_surface;
uniform sampler2D u_depth;
#endif

uniform vec4 u_projection;     // T_DC's (0,0), (1,1), (2,2), (2,3): NDC back to camera frame C
uniform bool u_orthographic;
uniform mat3 u_R_WC;           // camera frame C's axes in the world; its origin is u_p_WEye
uniform vec2 u_size_px;
uniform float u_mm_per_px;     // a pixel's height in the world: at view depth 1 mm (perspective),
                               // or anywhere (orthographic)
uniform vec2 u_sample_xy[16];  // each sample's position in its pixel, 0..1 (GL_SAMPLE_POSITION)
uniform vec3 u_top_linear;     // the background's gradient, as shaders/background.frag draws it
uniform vec3 u_bottom_linear;
uniform bool u_ao;
uniform sampler2D u_ao_map;    // visibility 0..1 from ao_blur.frag, half size, bilinear

layout(location = 0) out vec4 o_color;

// the world point at window position xy (pixels) and window depth 0..1
vec3 WorldPoint(vec2 xy, float depth) {
  vec2 ndc = xy / u_size_px * 2.0 - 1.0;
  float ndc_z = depth * 2.0 - 1.0;
  vec3 p_C;
  if (u_orthographic) {
    p_C = vec3(ndc.x / u_projection.x, ndc.y / u_projection.y, (ndc_z - u_projection.w) / u_projection.z);
  } else {
    float z_C = -u_projection.w / (ndc_z + u_projection.z);
    p_C = vec3(ndc * (-z_C) / u_projection.xy, z_C);
  }
  // orthographic cameras have their eye on the far side of the picture plane too: the same frame
  return u_p_WEye + u_R_WC * p_C;
}

// the colour of one surface sample, linear light, tone mapped as the forward pass does
vec3 Shade(vec2 xy, float depth, Surface surface) {
  if (surface.roughness < 0.0) return surface.base_linear;  // unlit
  vec3 p_W = WorldPoint(xy, depth);
  // the pixel's footprint, for the shadow lookup (see KeyLightVisibility)
  float footprint_mm = u_mm_per_px * (u_orthographic ? 1.0 : distance(p_W, u_p_WEye));
  return ToneMap(ShadeSurface(p_W, surface.n_W, surface.base_linear, surface.metallic, surface.roughness, footprint_mm));
}

// two samples of a surface close enough to shade as one
bool Alike(Surface s0, float d0, Surface s1, float d1) {
  vec3 dc = abs(s1.base_linear - s0.base_linear);
  return s1.roughness == s0.roughness && s1.metallic == s0.metallic && dot(s0.n_W, s1.n_W) > 0.995 &&
         max(max(dc.r, dc.g), dc.b) < 0.004 && abs(d1 - d0) < 2e-5;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 color;
#ifndef MULTISAMPLED
  float depth = texelFetch(u_depth, p, 0).r;
  if (depth >= 1.0) discard;
  color = Shade(gl_FragCoord.xy, depth, UnpackSurface(texelFetch(u_surface, p, 0)));
#else
  float d0 = texelFetch(u_depth, p, 0).r;
  Surface s0 = UnpackSurface(texelFetch(u_surface, p, 0));
  bool any_surface = d0 < 1.0;
  bool alike = any_surface;
  for (int s = 1; s < u_samples; ++s) {
    float d = texelFetch(u_depth, p, s).r;
    any_surface = any_surface || d < 1.0;
    alike = alike && d < 1.0 && Alike(s0, d0, UnpackSurface(texelFetch(u_surface, p, s)), d);
  }
  if (!any_surface) discard;
  // a loop, not a branch: llvmpipe runs both sides of a branch that varies across a block of
  // pixels, but leaves a loop when no pixel of the block goes on, so a block of pixels that are
  // all alike shades once
  int shaded = alike ? 1 : u_samples;
  vec3 background = BackgroundGradient(gl_FragCoord.y, u_size_px.y, u_bottom_linear, u_top_linear);
  color = vec3(0.0);
  for (int s = 0; s < shaded; ++s) {
    float d = texelFetch(u_depth, p, s).r;
    // each at its own position, where its depth was found: at the pixel's centre a sample of a
    // steep face would be put inside the part and shadow itself
    vec3 shade = Shade(floor(gl_FragCoord.xy) + u_sample_xy[s], min(d, 0.999999),
                       UnpackSurface(texelFetch(u_surface, p, s)));
    color += d < 1.0 ? shade : background;
  }
  color /= float(shaded);
#endif
  if (u_ao) color *= texture(u_ao_map, gl_FragCoord.xy / vec2(2 * textureSize(u_ao_map, 0))).r;
  o_color = vec4(color, 1.0);
}
