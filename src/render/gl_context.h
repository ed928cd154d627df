// A headless OpenGL 4.5 core context from OSMesa or EGL, with the GL functions loaded from it.
// The libraries are opened at run time (dlopen), so one binary runs where either one exists.
// Private to src/render/; includes no GL header.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/gl_backend.h"

namespace unfurl {

class GlContext {
 public:
  using Proc = void (*)();

  // Opens the backend's library, makes a 4.5 core context current and loads every GL 1.0..4.5
  // function from it. Throws SystemError "OSMesa: error: ..." or "EGL: error: ..." when the
  // library cannot be loaded, no 4.5 core context can be made, or a core function is missing.
  static std::unique_ptr<GlContext> Create(GlBackend backend);

  virtual ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread and points the GL functions of gl_api.h at
  // its own. The pointers are process-wide: GL calls go to the context made current last.
  // Throws SystemError.
  void MakeCurrent();

  // GL_RENDERER; GL_VERSION; the backend, e.g.
  // "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6; EGL surfaceless"
  const std::string& Description() const { return description_; }

 protected:
  GlContext() = default;

  // For the backends' Create: with the native context current, loads the functions through
  // GetProc, checks that all of 4.5 core is there, and writes the description ending in `backend`.
  void Load(const std::string& backend);

  // "OSMesa" or "EGL": the subject of this backend's errors
  virtual const char* Subject() const = 0;
  virtual void MakeCurrentNative() = 0;        // throws SystemError
  virtual Proc GetProc(const char* name) const = 0;

 private:
  std::vector<Proc> functions_;  // kGlFunctionCount entries, kGlFunctionNames' order
  std::string description_;
};

// The two backends, in gl_context_osmesa.cpp and gl_context_egl.cpp; as GlContext::Create.
std::unique_ptr<GlContext> CreateOsMesaContext();
std::unique_ptr<GlContext> CreateEglContext();

// dlopen(name) once per process, never closed: Mesa's drivers do not survive being unloaded.
// Throws SystemError "<subject>: error: cannot load <name> (<dlerror>); <hint>".
void* OpenLibrary(const char* subject, const char* name, const char* hint);
// dlsym, or SystemError "<subject>: error: <library> has no <symbol>"
GlContext::Proc LibrarySymbol(const char* subject, void* library, const char* library_name,
                              const char* symbol);

}  // namespace unfurl
