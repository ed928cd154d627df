// The opaque items' surface, one 64-bit texel a sample (shaders/gbuffer.frag writes it,
// shaders/deferred.frag reads it; both include this file): the unit normal in octahedral form, 12
// bits a coordinate, and the roughness in 8 bits (0: unlit) in one word; the base colour
// square-root encoded (precision where the eye wants it), 8 bits a channel, and the metallic in 8
// bits in the other; as four 16-bit channels.
struct Surface {
  vec3 n_W;
  float roughness;  // < 0: unlit
  vec3 base_linear;
  float metallic;
};

uvec4 PackSurface(vec3 n_W, bool unlit, float roughness, vec3 base_linear, float metallic) {
  vec3 n = n_W / (abs(n_W.x) + abs(n_W.y) + abs(n_W.z));
  vec2 s = vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  vec2 p = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * s;
  uvec2 q = uvec2(round(clamp(p * 0.5 + 0.5, 0.0, 1.0) * 4095.0));
  uint r = unlit ? 0u : uint(round(clamp(roughness, 1.0 / 255.0, 1.0) * 255.0));
  uvec3 c = uvec3(round(sqrt(clamp(base_linear, 0.0, 1.0)) * 255.0));
  uint m = uint(round(Saturate(metallic) * 255.0));
  uint w0 = q.x | (q.y << 12) | (r << 24);
  uint w1 = c.r | (c.g << 8) | (c.b << 16) | (m << 24);
  return uvec4(w0 & 0xffffu, w0 >> 16, w1 & 0xffffu, w1 >> 16);
}

Surface UnpackSurface(uvec4 t) {
  uint w0 = t.x | (t.y << 16);
  uint w1 = t.z | (t.w << 16);
  vec2 p = vec2(uvec2(w0 & 0xfffu, (w0 >> 12) & 0xfffu)) / 4095.0 * 2.0 - 1.0;
  vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  float fold = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -fold : fold, n.y >= 0.0 ? -fold : fold);
  Surface s;
  s.n_W = normalize(n);
  uint r = w0 >> 24;
  s.roughness = r == 0u ? -1.0 : float(r) / 255.0;
  vec3 c = vec3(uvec3(w1 & 0xffu, (w1 >> 8) & 0xffu, (w1 >> 16) & 0xffu)) / 255.0;
  s.base_linear = c * c;
  s.metallic = float(w1 >> 24) / 255.0;
  return s;
}
