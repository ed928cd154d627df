// Prepended (after shaders/common.glsl) to the full-screen programs that read the scene's depth and
// surfaces when they are multisampled: each program is compiled for the sample count it reads, so
// no sampler goes unbound and no branch on it runs both ways.
#define MULTISAMPLED 1
