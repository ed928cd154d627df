// What every backend shares: choosing one, loading and installing the GL functions, the
// description, and opening shared libraries at run time.
#include "render/gl_context.h"

#include <dlfcn.h>

#include <map>
#include <mutex>

#include "core/error.h"
#include "render/gl_api.h"

namespace unfurl {
namespace {

// the context whose functions the pointers of gl_api.h hold now; null when none
const GlContext* installed = nullptr;

// glGetString as text, "?" where the driver returns null
std::string GlString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "?";
}

}  // namespace

std::unique_ptr<GlContext> GlContext::Create(GlBackend backend) {
  switch (backend) {
    case GlBackend::kOsMesa:
      return CreateOsMesaContext();
    case GlBackend::kEgl:
      return CreateEglContext();
  }
  UNFURL_CHECK(!"a GlBackend the switch does not handle");
  return nullptr;
}

GlContext::~GlContext() {
  if (installed == this) {
    // a stray call after the context is gone crashes on a null pointer, not in a freed driver
    InstallGlFunctions(nullptr);
    installed = nullptr;
  }
}

void GlContext::MakeCurrent() {
  MakeCurrentNative();
  if (installed != this) {
    InstallGlFunctions(functions_.data());
    installed = this;
  }
}

void GlContext::Load(const std::string& backend) {
  // Mesa's GetProcAddress answers any name it knows, and glvnd's answers any name at all, so a
  // null here means a library that really lacks the function; every one of 4.5 core is required
  // (the renderer uses some today, and any may be used tomorrow). A core function missing under
  // its own name is asked for under its ARB extension's name, which GL 4.5 promoted unchanged:
  // Mesa 22.3's OSMesa, loaded into a process where EGL's Mesa already runs, knows
  // glGetnTexImage, glGetnCompressedTexImage and glGetnUniformdv only as ...ARB (measured).
  functions_.assign(kGlFunctionCount, nullptr);
  for (int i = 0; i < kGlFunctionCount; ++i) {
    Proc function = GetProc(kGlFunctionNames[i]);
    if (function == nullptr) function = GetProc((std::string(kGlFunctionNames[i]) + "ARB").c_str());
    if (function == nullptr) {
      const int version = kGlFunctionVersions[i];
      throw SystemError(Subject(), std::string("the OpenGL 4.5 core context has no ") +
                                       kGlFunctionNames[i] + " (core since GL " +
                                       std::to_string(version / 10) + "." +
                                       std::to_string(version % 10) + ")");
    }
    functions_[static_cast<std::size_t>(i)] = function;
  }
  InstallGlFunctions(functions_.data());
  installed = this;
  description_ = GlString(GL_RENDERER) + "; " + GlString(GL_VERSION) + "; " + backend;
}

void* OpenLibrary(const char* subject, const char* name, const char* hint) {
  // one handle per name for the whole process; a failure is retried on the next call
  static std::mutex mutex;
  static std::map<std::string, void*> opened;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto it = opened.find(name);
  if (it != opened.end()) return it->second;
  void* library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* reason = dlerror();
    throw SystemError(subject, std::string("cannot load ") + name + " (" +
                                   (reason != nullptr ? reason : "no reason given") + "); " + hint);
  }
  opened[name] = library;
  return library;
}

GlContext::Proc LibrarySymbol(const char* subject, void* library, const char* library_name,
                              const char* symbol) {
  void* address = dlsym(library, symbol);
  if (address == nullptr) {
    throw SystemError(subject, std::string(library_name) + " has no " + symbol);
  }
  // POSIX guarantees that a dlsym address converts to a function pointer
  return reinterpret_cast<GlContext::Proc>(address);
}

}  // namespace unfurl
