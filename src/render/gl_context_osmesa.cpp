// The OSMesa backend: libOSMesa.so.8 opened at run time, an off-screen 4.5 core context drawing
// into a 1x1 buffer (the renderer draws into its own framebuffers). Mesa removed OSMesa in 25.1.
// The only file that includes GL/osmesa.h: it pulls GL/gl.h, which clashes with glcorearb.h.
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "render/gl_context.h"

namespace unfurl {
namespace {

constexpr const char* kSubject = "OSMesa";
constexpr const char* kLibrary = "libOSMesa.so.8";

// the four entry points unfurl uses, taken from the library once per process
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

const OsMesaApi& Api() {
  static const OsMesaApi api = [] {
    void* library = OpenLibrary(kSubject, kLibrary, "try --gl egl");
    auto symbol = [library](const char* name) {
      return LibrarySymbol(kSubject, library, kLibrary, name);
    };
    OsMesaApi a;
    a.create_context_attribs =
        reinterpret_cast<decltype(a.create_context_attribs)>(symbol("OSMesaCreateContextAttribs"));
    a.make_current = reinterpret_cast<decltype(a.make_current)>(symbol("OSMesaMakeCurrent"));
    a.destroy_context =
        reinterpret_cast<decltype(a.destroy_context)>(symbol("OSMesaDestroyContext"));
    a.get_proc_address =
        reinterpret_cast<decltype(a.get_proc_address)>(symbol("OSMesaGetProcAddress"));
    return a;
  }();  // a throw leaves it unset, so the next call tries again
  return api;
}

class OsMesaContext final : public GlContext {
 public:
  static std::unique_ptr<GlContext> Create() {
    auto context = std::make_unique<OsMesaContext>();
    context->MakeCurrentNative();
    context->Load("OSMesa");
    return context;
  }

  OsMesaContext() {
    // Mesa 22.3's OSMesa dereferences a null screen when GALLIUM_DRIVER names a driver it cannot
    // load (seen: GALLIUM_DRIVER=nonexistent crashes inside OSMesaCreateContextAttribs), so refuse
    // such a setting here rather than crash
    const char* driver = std::getenv("GALLIUM_DRIVER");
    if (driver != nullptr && *driver != '\0' && std::string(driver) != "llvmpipe" &&
        std::string(driver) != "softpipe") {
      throw SystemError(kSubject, std::string("GALLIUM_DRIVER=") + driver +
                                      " is not a driver OSMesa can run (llvmpipe or softpipe)");
    }
    const OsMesaApi& api = Api();
    // clang-format off
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 0,  // depth lives in the renderer's framebuffers
                              OSMESA_STENCIL_BITS, 0,
                              OSMESA_ACCUM_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 4,
                              OSMESA_CONTEXT_MINOR_VERSION, 5,
                              0};
    // clang-format on
    context_ = api.create_context_attribs(attributes, nullptr);
    if (context_ == nullptr) {
      throw SystemError(kSubject, "cannot create an OpenGL 4.5 core context");
    }
  }

  ~OsMesaContext() override {
    if (context_ != nullptr) Api().destroy_context(context_);
  }

  const char* Subject() const override { return kSubject; }

  void MakeCurrentNative() override {
    if (!Api().make_current(context_, dummy_pixel_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw SystemError(kSubject, "cannot make the OpenGL context current");
    }
  }

  Proc GetProc(const char* name) const override { return Api().get_proc_address(name); }

 private:
  OSMesaContext context_ = nullptr;
  std::array<std::uint8_t, 4> dummy_pixel_{};  // OSMesa wants a buffer; we draw into FBOs
};

}  // namespace

std::unique_ptr<GlContext> CreateOsMesaContext() { return OsMesaContext::Create(); }

}  // namespace unfurl
