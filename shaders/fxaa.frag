// Fast approximate anti-aliasing (after Lottes' FXAA 3.11, "quality" form), one pass over the
// resolved picture, for --fxaa: where the luma around a pixel changes by more than a threshold,
// the edge's direction is found from the 3x3 neighbourhood, the edge is followed both ways to its
// ends, and the pixel is resampled (bilinear) across the edge by how far it lies from the nearer
// end, which is what coverage would have given it; single pixels of high contrast are blended
// with their neighbours (sub-pixel aliasing). Works on the stored sRGB bytes, as FXAA expects, and
// writes them as they come out (no encode): deterministic, no time or noise.

uniform sampler2D u_color;  // the resolved picture, its sRGB bytes unconverted, bilinear

layout(location = 0) out vec4 o_color;

const float kEdgeThresholdMin = 0.0312;  // luma range under which nothing is done (dark areas)
const float kEdgeThreshold = 0.125;      // and relative to the neighbourhood's brightest
const float kSubpixel = 0.75;            // how strongly a lone pixel is blended
// the steps, in pixels, by which an edge is followed either way (FXAA's quality presets grow them
// the same way): 8 taps reach 20.5 pixels
const int kSearchSteps = 8;
const float kStep[kSearchSteps] = float[kSearchSteps](1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 4.0, 8.0);

float Luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float LumaAt(vec2 uv) { return Luma(texture(u_color, uv).rgb); }

void main() {
  vec2 texel = 1.0 / vec2(textureSize(u_color, 0));
  vec2 uv = gl_FragCoord.xy * texel;
  vec4 centre = texture(u_color, uv);
  float lc = Luma(centre.rgb);
  float ln = Luma(textureOffset(u_color, uv, ivec2(0, 1)).rgb);
  float ls = Luma(textureOffset(u_color, uv, ivec2(0, -1)).rgb);
  float le = Luma(textureOffset(u_color, uv, ivec2(1, 0)).rgb);
  float lw = Luma(textureOffset(u_color, uv, ivec2(-1, 0)).rgb);
  float lo = min(lc, min(min(ln, ls), min(le, lw)));
  float hi = max(lc, max(max(ln, ls), max(le, lw)));
  float range = hi - lo;
  o_color = centre;  // no edge here: the pixel as it is
  // the rest in a loop run once or not at all: llvmpipe runs both sides of a branch that varies
  // across a block of pixels, but leaves a loop when no pixel of the block goes on, so a block
  // with no edge costs the five taps above
  for (int edge = range < max(kEdgeThresholdMin, kEdgeThreshold * hi) ? 0 : 1; edge > 0; --edge) {
    float lne = Luma(textureOffset(u_color, uv, ivec2(1, 1)).rgb);
    float lnw = Luma(textureOffset(u_color, uv, ivec2(-1, 1)).rgb);
    float lse = Luma(textureOffset(u_color, uv, ivec2(1, -1)).rgb);
    float lsw = Luma(textureOffset(u_color, uv, ivec2(-1, -1)).rgb);

    // the edge runs along x when luma changes most along y
    float across_y = 2.0 * abs(ln + ls - 2.0 * lc) + abs(lne + lse - 2.0 * le) + abs(lnw + lsw - 2.0 * lw);
    float across_x = 2.0 * abs(le + lw - 2.0 * lc) + abs(lne + lnw - 2.0 * ln) + abs(lse + lsw - 2.0 * ls);
    bool horizontal = across_y >= across_x;
    // which side of the pixel the edge lies on: toward the neighbour across it that differs more
    float l_neg = horizontal ? ls : lw;
    float l_pos = horizontal ? ln : le;
    float g_neg = abs(l_neg - lc), g_pos = abs(l_pos - lc);
    bool toward_neg = g_neg >= g_pos;
    float across = (horizontal ? texel.y : texel.x) * (toward_neg ? -1.0 : 1.0);
    float gradient = 0.25 * max(g_neg, g_pos);
    float l_edge = 0.5 * (lc + (toward_neg ? l_neg : l_pos));

    // follow the edge, half a pixel toward that side, both ways until the luma leaves it
    vec2 on_edge = uv + (horizontal ? vec2(0.0, 0.5 * across) : vec2(0.5 * across, 0.0));
    vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    vec2 up = on_edge + kStep[0] * along, down = on_edge - kStep[0] * along;
    float d_up = LumaAt(up) - l_edge, d_down = LumaAt(down) - l_edge;
    bool end_up = abs(d_up) >= gradient, end_down = abs(d_down) >= gradient;
    for (int i = 1; i < kSearchSteps && !(end_up && end_down); ++i) {
      if (!end_up) {
        up += kStep[i] * along;
        d_up = LumaAt(up) - l_edge;
        end_up = abs(d_up) >= gradient;
      }
      if (!end_down) {
        down -= kStep[i] * along;
        d_down = LumaAt(down) - l_edge;
        end_down = abs(d_down) >= gradient;
      }
  }
  float dist_up = horizontal ? up.x - uv.x : up.y - uv.y;
  float dist_down = horizontal ? uv.x - down.x : uv.y - down.y;
  bool up_nearer = dist_up < dist_down;
  float offset = 0.5 - min(dist_up, dist_down) / (dist_up + dist_down);
  // only where the nearer end turns the way that puts this pixel on the edge's other side
  bool centre_darker = lc < l_edge;
  if (((up_nearer ? d_up : d_down) < 0.0) == centre_darker) offset = 0.0;

  // a lone pixel: the 3x3 mean against it
  float mean = (2.0 * (ln + ls + le + lw) + (lne + lnw + lse + lsw)) / 12.0;
  float sub = smoothstep(0.0, 1.0, Saturate(abs(mean - lc) / range));
  offset = max(offset, sub * sub * kSubpixel);

  vec2 at = uv + (horizontal ? vec2(0.0, offset * across) : vec2(offset * across, 0.0));
  o_color = vec4(texture(u_color, at).rgb, 1.0);
  }
}
