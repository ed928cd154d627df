// Headless OpenGL 4.5 core renderer on OSMesa or EGL (llvmpipe, or a GPU): a DrawList in, an sRGB
// Image out.
// Multisampled FBO, depth test, embedded shaders; meshes uploaded once, on first sight.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "animate/draw_list.h"
#include "core/image.h"
#include "render/gl_backend.h"

namespace unfurl {

// One pass of a frame: the calling thread's wall time issuing it (on llvmpipe that includes vertex
// shading and binning, which run on the calling thread) and the GL timeline's, from a timestamp
// query at its start to one at the next pass's start (llvmpipe stamps them as its raster threads
// reach them, so it is the rasterisation and shading of the pass, plus any wait for the next).
struct PassTime {
  const char* name = "";  // a string literal of the renderer's
  double cpu_s = 0.0;
  double gl_s = 0.0;
};

// Wall time of one Render() call's stages, seconds: uploading and drawing until glFinish returns
// (shadow map, scene, MSAA resolve), then reading the pixels back into the Image; and the passes
// in the order drawn (only those the frame drew).
struct RenderTimes {
  double draw_s = 0.0;
  double read_back_s = 0.0;
  std::vector<PassTime> passes;
};

struct RenderOptions {
  int width = 960;
  int height = 540;
  int msaa = 4;  // 1 = no multisampling; clamped to GL_MAX_SAMPLES
  GlBackend backend = GlBackend::kOsMesa;  // the library that makes the context (--gl)
  // after the samples are resolved, fast approximate anti-aliasing (shaders/fxaa.frag) over the
  // picture (--fxaa): a cheaper smoothing of edges than more samples
  bool fxaa = false;
};

class Renderer {
 public:
  // Creates the backend's context and framebuffers. Throws SystemError ("OSMesa: error: ...",
  // "EGL: error: ...") when the backend's library cannot be loaded or no OpenGL 4.5 core context
  // can be made, and InputError for a size or sample count out of range.
  explicit Renderer(const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one frame and reads it back, rows top to bottom. Meshes are kept on the GPU by address
  // and MeshIdentity (another mesh made where a freed one was is uploaded anew): a mesh must not
  // change in place while the renderer lives, unless the item holds it as its frame_mesh, which is
  // uploaded for this frame alone. Deterministic for the same inputs. Precondition: at most 8
  // lights (shaders/mesh.frag's kMaxLights), none of zero direction (else InternalError: a bug of
  // the caller). A camera it cannot use is a bug (InternalError): animate's
  // CheckViewCamera refuses those first, with the scene line.
  Image Render(const DrawList& list);
  // The same into `image`, whose buffer is reused when it already has the renderer's size (so a
  // frame loop allocates nothing); the same bytes as Render(list).
  void Render(const DrawList& list, Image* image);

  // the stages of the last Render() call that drew a frame
  RenderTimes LastFrameTimes() const;

  // GL_RENDERER, GL_VERSION and the backend, e.g.
  // "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6; EGL surfaceless"
  std::string Description() const;
  // the samples a pixel the colour buffer really has: RenderOptions::msaa, or fewer where the
  // context supports fewer (llvmpipe: 4); what the manifest records, as it made the pixels
  int Samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace unfurl
