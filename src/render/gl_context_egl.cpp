// The EGL backend: libEGL.so.1 opened at run time, a 4.5 core context with no surface on Mesa's
// surfaceless platform (OSMesa's successor; it picks a GPU's render node when there is one), or
// else on the first display of the device platform (EGL_EXT_platform_device) that initialises.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/gl_context.h"

namespace unfurl {
namespace {

constexpr const char* kSubject = "EGL";
constexpr const char* kLibrary = "libEGL.so.1";

// whether a space-separated extension string names `name` (whole words only)
bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

std::string ErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: {
      char text[16];
      std::snprintf(text, sizeof text, "0x%04x", static_cast<unsigned>(error));
      return text;
    }
  }
}

// the entry points unfurl uses: EGL 1.4's from the library, the extensions' through
// eglGetProcAddress (null where the library lacks them)
struct EglApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLQUERYSTRINGPROC query_string = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC get_current_context = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;

  std::string LastError() const { return ErrorName(get_error()); }
};

const EglApi& Api() {
  static const EglApi api = [] {
    // Mesa's EGL prints warnings to stderr ("failed to create dri2 screen") before it returns
    // the error unfurl reports on one line; a user's own EGL_LOG_LEVEL is kept
    setenv("EGL_LOG_LEVEL", "fatal", 0);
    void* library = OpenLibrary(kSubject, kLibrary, "try --gl osmesa");
    auto symbol = [library](const char* name) {
      return LibrarySymbol(kSubject, library, kLibrary, name);
    };
    EglApi a;
    a.get_proc_address = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(symbol("eglGetProcAddress"));
    a.get_error = reinterpret_cast<PFNEGLGETERRORPROC>(symbol("eglGetError"));
    a.query_string = reinterpret_cast<PFNEGLQUERYSTRINGPROC>(symbol("eglQueryString"));
    a.initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(symbol("eglInitialize"));
    a.choose_config = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(symbol("eglChooseConfig"));
    a.bind_api = reinterpret_cast<PFNEGLBINDAPIPROC>(symbol("eglBindAPI"));
    a.create_context = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(symbol("eglCreateContext"));
    a.destroy_context = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(symbol("eglDestroyContext"));
    a.make_current = reinterpret_cast<PFNEGLMAKECURRENTPROC>(symbol("eglMakeCurrent"));
    a.get_current_context =
        reinterpret_cast<PFNEGLGETCURRENTCONTEXTPROC>(symbol("eglGetCurrentContext"));
    a.get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        a.get_proc_address("eglGetPlatformDisplayEXT"));
    a.query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(a.get_proc_address("eglQueryDevicesEXT"));
    a.query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        a.get_proc_address("eglQueryDeviceStringEXT"));
    return a;
  }();  // a throw leaves it unset, so the next call tries again
  return api;
}

// An initialised display, kept for the whole process: eglTerminate is not reference-counted, so
// terminating it with one renderer would pull the context from under another one.
struct EglDisplay {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;  // "EGL surfaceless", "EGL device /dev/dri/renderD128"
  bool no_config = false;  // EGL_KHR_no_config_context: a context needs no EGLConfig
};

// Surfaceless first, then the devices, hardware before software. Throws SystemError naming
// what each platform answered.
EglDisplay OpenDisplay() {
  const EglApi& api = Api();
  const char* client = api.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr || !HasExtension(client, "EGL_EXT_platform_base") ||
      api.get_platform_display == nullptr) {
    throw SystemError(kSubject, "libEGL.so.1 has no EGL_EXT_platform_base (EGL 1.4 client "
                                "extensions); try --gl osmesa");
  }
  std::string tried;
  auto initialise = [&](EGLDisplay display, const std::string& platform) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY) {
      tried += (tried.empty() ? "" : "; ") + platform + ": no display (" + api.LastError() + ")";
      return false;
    }
    if (!api.initialize(display, &major, &minor)) {
      tried += (tried.empty() ? "" : "; ") + platform + ": eglInitialize failed (" +
               api.LastError() + ")";
      return false;
    }
    return true;
  };

  EglDisplay result;
  if (HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    const EGLDisplay display =
        api.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (initialise(display, "surfaceless")) {
      result.display = display;
      result.platform = "EGL surfaceless";
    }
  } else {
    tried = "no EGL_MESA_platform_surfaceless";
  }
  if (result.display == EGL_NO_DISPLAY && HasExtension(client, "EGL_EXT_platform_device") &&
      api.query_devices != nullptr && api.query_device_string != nullptr) {
    EGLint count = 0;
    api.query_devices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0) api.query_devices(count, devices.data(), &count);
    devices.resize(static_cast<std::size_t>(std::max(count, 0)));
    // a GPU before Mesa's software device
    std::vector<std::size_t> order;
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t i = 0; i < devices.size(); ++i) {
        const bool software = HasExtension(api.query_device_string(devices[i], EGL_EXTENSIONS),
                                           "EGL_MESA_device_software");
        if (software == (pass == 1)) order.push_back(i);
      }
    }
    for (std::size_t i : order) {
      const char* file = api.query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
      const std::string name = "device " + (file != nullptr ? std::string(file) : std::to_string(i));
      const EGLDisplay display = api.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (initialise(display, name)) {
        result.display = display;
        result.platform = "EGL " + name;
        break;
      }
    }
    if (devices.empty()) tried += "; no EGL devices";
  }
  if (result.display == EGL_NO_DISPLAY) {
    const char* driver = std::getenv("GALLIUM_DRIVER");
    const std::string hint = driver != nullptr && *driver != '\0'
                                 ? std::string(", with GALLIUM_DRIVER=") + driver
                                 : std::string();
    throw SystemError(kSubject, "no display could be initialised (" + tried + ")" + hint);
  }
  const char* extensions = api.query_string(result.display, EGL_EXTENSIONS);
  if (!HasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    throw SystemError(kSubject, result.platform + " has no EGL_KHR_surfaceless_context");
  }
  result.no_config = HasExtension(extensions, "EGL_KHR_no_config_context");
  return result;
}

const EglDisplay& Display() {
  static std::mutex mutex;
  static EglDisplay display;
  const std::lock_guard<std::mutex> lock(mutex);
  if (display.display == EGL_NO_DISPLAY) display = OpenDisplay();  // retried after a failure
  return display;
}

class EglContext final : public GlContext {
 public:
  static std::unique_ptr<GlContext> Create() {
    auto context = std::make_unique<EglContext>();
    context->MakeCurrentNative();
    context->Load(Display().platform);
    return context;
  }

  EglContext() : display_(Display().display) {
    const EglApi& api = Api();
    if (!api.bind_api(EGL_OPENGL_API)) {
      throw SystemError(kSubject, "no desktop OpenGL (eglBindAPI: " + api.LastError() + ")");
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!Display().no_config) {
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!api.choose_config(display_, wanted, &config, 1, &count) || count < 1) {
        throw SystemError(kSubject, "no EGLConfig renders OpenGL (" + api.LastError() + ")");
      }
    }
    // clang-format off
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                                 EGL_CONTEXT_MINOR_VERSION, 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    // clang-format on
    context_ = api.create_context(display_, config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      throw SystemError(kSubject, "cannot create an OpenGL 4.5 core context (" + api.LastError() + ")");
    }
  }

  ~EglContext() override {
    const EglApi& api = Api();
    if (api.get_current_context() == context_) {
      api.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    api.destroy_context(display_, context_);
  }

  const char* Subject() const override { return kSubject; }

  void MakeCurrentNative() override {
    const EglApi& api = Api();
    if (!api.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw SystemError(kSubject, "cannot make the OpenGL context current (" + api.LastError() + ")");
    }
  }

  Proc GetProc(const char* name) const override { return Api().get_proc_address(name); }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> CreateEglContext() { return EglContext::Create(); }

}  // namespace unfurl
