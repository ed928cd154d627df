// Which library makes the OpenGL context: OSMesa (Mesa < 25.1) or EGL (its successor, and GPUs).
// Plain data: no GL header, so the app and the scene options may name a backend.
#pragma once

#include <optional>
#include <string>

namespace unfurl {

enum class GlBackend { kOsMesa, kEgl };

// "osmesa" or "egl", as --gl spells them
inline const char* GlBackendName(GlBackend backend) {
  return backend == GlBackend::kEgl ? "egl" : "osmesa";
}

// the backend --gl names, or nothing for a name that is neither
inline std::optional<GlBackend> ParseGlBackend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsMesa;
  if (name == "egl") return GlBackend::kEgl;
  return std::nullopt;
}

}  // namespace unfurl
