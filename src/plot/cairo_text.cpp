// Text settings shared by plots, overlays and diagrams, and their SVGs' stable ids (cairo_text.h).
#include "plot/cairo_text.h"

#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

#include "core/warning.h"

namespace unfurl {

std::string FontFallback() {
  // what fontconfig gives Cairo for our family: itself when installed, else its substitute
  std::string found;
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(kFontFamily));
  if (pattern == nullptr) return found;
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(nullptr, pattern, &result);
  FcChar8* family = nullptr;
  FcChar8* file = nullptr;
  if (match != nullptr && FcPatternGetString(match, FC_FAMILY, 0, &family) == FcResultMatch &&
      FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch) {
    found = reinterpret_cast<const char*>(family);
  }
  if (match != nullptr) FcPatternDestroy(match);
  FcPatternDestroy(pattern);
  return found;
}

namespace {

// Once a process: a machine without DejaVu Sans still gets its text, in the font fontconfig
// substitutes (named in the warning), or in
// Cairo's own built-in font when fontconfig has none (seen: Greek letters then draw as boxes); either way its pictures differ from ours.
void CheckFontOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    const std::string family = FontFallback();
    if (family == kFontFamily) return;
    Warn(SourceLoc{}, std::string("font '") + kFontFamily + "' is not installed (Debian: fonts-dejavu-core); " +
                          (family.empty() ? std::string("no font is, so text is drawn in Cairo's built-in outline font, "
                                                         "which has no Greek letters")
                                          : "text is drawn in '" + family + "' instead") +
                          ", and pictures with text will differ from references made with it");
  });
}

}  // namespace

void SetFont(cairo_t* cr, double size, bool bold) {
  CheckFontOnce();
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

FontLine LineOf(cairo_t* cr) {
  cairo_font_extents_t e;
  cairo_font_extents(cr, &e);
  return {e.ascent, e.descent};
}

double TextWidth(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

std::string RenumberSvgSurfaceIds(const std::string& svg) {
  static const std::string kPrefix = "surface";
  std::vector<std::pair<std::string, int>> seen;
  std::string out;
  out.reserve(svg.size());
  std::size_t pos = 0;
  for (;;) {
    const std::size_t hit = svg.find(kPrefix, pos);
    if (hit == std::string::npos) break;
    std::size_t end = hit + kPrefix.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    out.append(svg, pos, hit - pos);
    if (end == hit + kPrefix.size()) {
      out += kPrefix;
    } else {
      const std::string id = svg.substr(hit + kPrefix.size(), end - hit - kPrefix.size());
      auto it = std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == id; });
      if (it == seen.end()) it = seen.insert(seen.end(), {id, static_cast<int>(seen.size()) + 1});
      out += kPrefix + std::to_string(it->second);
    }
    pos = end;
  }
  out.append(svg, pos, std::string::npos);
  return out;
}

cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

cairo_status_t AppendChars(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::string*>(closure);
  out->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace unfurl
