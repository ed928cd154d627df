// Shared by every program: constants and small colour helpers. The loader prepends
// "#version 450 core"; this file comes before each stage's own file.

const float kPi = 3.14159265358979;

float Saturate(float x) { return clamp(x, 0.0, 1.0); }

// A highlight shoulder: identity below kKnee, then an exponential roll-off toward 1, with
// matching slope at the knee. Keeps material colours as authored and stops hard clipping.
vec3 ToneMap(vec3 c_linear) {
  const float kKnee = 0.8;
  vec3 over = max(c_linear - kKnee, 0.0);
  vec3 rolled = kKnee + (1.0 - kKnee) * (1.0 - exp(-over / (1.0 - kKnee)));
  return mix(c_linear, rolled, step(kKnee, c_linear));
}


// The background's vertical gradient in linear light at window row y (0.5 at the bottom row's
// centre): the top row exactly `top`, the bottom row exactly `bottom`.
vec3 BackgroundGradient(float y, float height_px, vec3 bottom, vec3 top) {
  return mix(bottom, top, Saturate((y - 0.5) / max(height_px - 1.0, 1.0)));
}
