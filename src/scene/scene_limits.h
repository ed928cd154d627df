// What a scene may ask for: the file's size, each list's length, each string's, and the range of
// the numbers a camera and a part's placement may take. Generous above any real scene, low enough
// that `check` passing means the render fits a CI machine. The README's scene reference lists them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace unfurl {

// the scene file itself: a real one is a few kB
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t{4} << 20;  // 4 MiB

// A view's, composite's, figure's or the scene's name becomes part of file names
// (frames/<view>_NNNNN.png.tmp-PID, figures/deployed_<view>.png, video/<view>.mp4,
// out/<scene>/<scene>.glb, a diff report's images/deployed_<view>_expected.png, a golden
// alternate's <name>_N.png): 128 characters leave room for the longest of them within NAME_MAX (255).
inline constexpr std::size_t kMaxNameLength = 128;
// a composite plot's column or `*` pattern: the solved table's columns are under 32 characters
inline constexpr std::size_t kMaxPatternLength = 128;
// any other string: a title, a caption, a label's text, a part's name or file path (PATH_MAX)
inline constexpr std::size_t kMaxStringLength = 4096;

// the number of tables of each [[...]] a scene may have
inline constexpr std::size_t kMaxViews = 64;        // one contact-sheet row and a frame sequence each
inline constexpr std::size_t kMaxComposites = 64;   // likewise
inline constexpr std::size_t kMaxFigures = 256;
inline constexpr std::size_t kMaxParts = 1000;
inline constexpr std::size_t kMaxLabels = 1000;
inline constexpr std::size_t kMaxLegendEntries = 64;  // more rows than fit beside a picture
inline constexpr std::size_t kMaxRingPerturbations = 1000;
inline constexpr std::size_t kMaxKeyframes = 1000;  // a view's [[view.keyframe]]s
// a view's frame_at instants: each is a model evaluated to frame the camera
inline constexpr std::size_t kMaxFrameAt = 100;
// any other array (show, hide, frame_on, every_rib, ribs, ribs_of, a composite plot's y,
// rope_offsets_mm, rib_mass_parts, rib_densities_g_cm3)
inline constexpr std::size_t kMaxListLength = 1000;

// a camera's distance as a multiple of the framed distance (dolly_to, a keyframe's distance):
// beyond 100 the antenna is a few pixels, below 0.01 the camera sits inside it; 1e20 makes the
// near and far planes one number
inline constexpr double kMinDistanceScale = 0.01;
inline constexpr double kMaxDistanceScale = 100.0;
// an angle a camera turns or a part is rotated by, in degrees: ten turns either way
inline constexpr double kMaxAngleDeg = 3600.0;
// a position or offset's component (a camera, its target, a part's translation, a label's
// point): 1 km from the antenna, where a float still resolves 0.1 mm
inline constexpr double kMaxCoordinateMm = 1e6;

// a picture's side in pixels, the frames of a render and their rate: [render] and the command
// line's --size, --frames and --fps alike
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 8192;
inline constexpr int kMaxFrames = 100000;
inline constexpr double kMinFps = 0.001;
inline constexpr double kMaxFps = 1000.0;

// the samples a pixel may take, on the command line (--msaa) and in [render] msaa alike
inline constexpr bool IsMsaaSamples(std::int64_t samples) {
  return samples == 1 || samples == 2 || samples == 4 || samples == 8;
}
inline constexpr const char* kMsaaChoices = "1, 2, 4 or 8";

}  // namespace unfurl
