// Tolerance options, set comparisons, the HTML report and the JSON result of image diffs.
#include "app/diff_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/count_text.h"
#include "core/error.h"
#include "image/png.h"
#include "output/file_writer.h"

namespace unfurl {

namespace fs = std::filesystem;

namespace {

std::string Number(double value) {
  if (std::isinf(value)) return "null";  // JSON has no infinity: an option that is off
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string SizeText(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

const char* KindName(DiffEntry::Kind kind) {
  switch (kind) {
    case DiffEntry::Kind::kCompared: return "compared";
    case DiffEntry::Kind::kSizeMismatch: return "size mismatch";
    case DiffEntry::Kind::kMissing: return "missing";
    case DiffEntry::Kind::kExtra: return "extra";
    case DiffEntry::Kind::kUnreadable: return "unreadable";
  }
  return "compared";
}

const char* EntryStatus(const DiffEntry& e) {
  return e.unreadable() ? "error" : e.failed() ? "fail" : e.warned() ? "warn" : "pass";
}

// the set's result: "error" where an image could not be read, else the verdict's name
std::string ResultName(const std::vector<DiffEntry>& entries) {
  return UnreadableCount(entries) > 0 ? "error" : VerdictName(OverallVerdict(entries));
}

}  // namespace

std::vector<OptionSpec> DiffOptionSpecs() {
  return {{"--fail", true, ""},         {"--fail-percent", true, ""}, {"--hard-fail", true, ""},
          {"--allow-failures", true, ""}, {"--warn", true, ""},         {"--warn-percent", true, ""},
          {"--hard-warn", true, ""},      {"--perceptual", false, ""},  {"--threshold", true, ""},
          {"--include-aa", false, ""},    {"--alpha", true, ""}};
}

DiffOptions ReadDiffOptions(const ParsedArgs& parsed) {
  DiffOptions o;
  auto unit = [&](const char* name, double* value) {
    if (parsed.Has(name)) *value = ParseDouble(name, parsed.Get(name), 0.0, 1.0);
  };
  auto percent = [&](const char* name, double* value) {
    if (parsed.Has(name)) *value = ParseDouble(name, parsed.Get(name), 0.0, 100.0);
  };
  unit("--fail", &o.fail);
  percent("--fail-percent", &o.fail_percent);
  unit("--hard-fail", &o.hard_fail);
  unit("--warn", &o.warn);
  percent("--warn-percent", &o.warn_percent);
  unit("--hard-warn", &o.hard_warn);
  unit("--threshold", &o.threshold);
  if (parsed.Has("--allow-failures")) {
    o.allow_failures = ParseInt("--allow-failures", parsed.Get("--allow-failures"), 0, 2000000000);
  }
  o.perceptual = parsed.Has("--perceptual");
  o.include_aa = parsed.Has("--include-aa");
  if (!o.perceptual && (o.include_aa || parsed.Has("--threshold"))) {
    throw InputError(std::string(o.include_aa ? "--include-aa" : "--threshold") +
                     ": applies to --perceptual only (the numeric test's threshold is --fail)");
  }
  if (parsed.Has("--alpha")) {
    const std::string alpha = parsed.Get("--alpha");
    if (alpha == "channel") {
      o.alpha = DiffAlpha::kChannel;
    } else if (alpha == "premultiplied") {
      o.alpha = DiffAlpha::kPremultiplied;
    } else {
      throw InputError("--alpha: expected channel or premultiplied, got '" + alpha + "'");
    }
  }
  return o;
}

DiffEntry CompareEntry(const std::string& name, const std::string& path_a, const Image& a,
                       const std::string& path_b, const Image& b, const DiffOptions& options) {
  DiffEntry e;
  e.name = name;
  e.path_a = path_a;
  e.path_b = path_b;
  if (a.width != b.width || a.height != b.height) {
    e.kind = DiffEntry::Kind::kSizeMismatch;
    e.note = "sizes differ: " + SizeText(a) + " and " + SizeText(b);
    e.result.same_size = false;
    e.png_a = EncodePng(a);
    e.png_b = EncodePng(b);
    return e;
  }
  e.result = CompareImages(a, b, options);
  if (e.failed() || e.warned()) {
    e.png_a = EncodePng(a);
    e.png_b = EncodePng(b);
    e.png_diff = EncodePng(MakeDiffImage(a, b, options));
  }
  return e;
}

std::string EntryLine(const DiffEntry& e, const DiffOptions& options) {
  switch (e.kind) {
    case DiffEntry::Kind::kCompared: {
      const char* word = e.failed() ? "FAIL" : e.warned() ? "WARN" : "PASS";
      return std::string(word) + " " + e.name + ": " + e.result.Summary(options) + (e.note.empty() ? "" : " (" + e.note + ")");
    }
    case DiffEntry::Kind::kSizeMismatch: return "FAIL " + e.name + ": " + e.note;
    case DiffEntry::Kind::kMissing: return "MISSING " + e.name + ": only in " + e.path_a + (e.note.empty() ? "" : " (" + e.note + ")");
    case DiffEntry::Kind::kExtra: return "EXTRA " + e.name + ": only in " + e.path_b + (e.note.empty() ? "" : " (" + e.note + ")");
    case DiffEntry::Kind::kUnreadable: return "ERROR " + e.name + ": " + e.note;
  }
  return e.name;
}

DiffVerdict OverallVerdict(const std::vector<DiffEntry>& entries) {
  DiffVerdict v = DiffVerdict::kPass;
  for (const DiffEntry& e : entries) {
    if (e.failed()) return DiffVerdict::kFail;
    if (e.warned()) v = DiffVerdict::kWarn;
  }
  return v;
}

long long UnreadableCount(const std::vector<DiffEntry>& entries) {
  return std::count_if(entries.begin(), entries.end(), [](const DiffEntry& e) { return e.unreadable(); });
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string DiffJson(const std::vector<DiffEntry>& entries, const DiffOptions& o) {
  std::string json = "{\n  \"result\": " + JsonString(ResultName(entries)) + ",\n";
  json += "  \"options\": {" +
          JsonFields({{"mode", JsonString(o.perceptual ? "perceptual" : "numeric")},
                      {"fail", Number(o.fail)},
                      {"fail_percent", Number(o.fail_percent)},
                      {"hard_fail", Number(o.hard_fail)},
                      {"allow_failures", std::to_string(o.allow_failures)},
                      {"warn", Number(o.warn)},
                      {"warn_percent", Number(o.warn_percent)},
                      {"hard_warn", Number(o.hard_warn)},
                      {"threshold", Number(o.threshold)},
                      {"include_aa", o.include_aa ? "true" : "false"},
                      {"alpha", JsonString(o.alpha == DiffAlpha::kChannel ? "channel" : "premultiplied")}}) +
          "},\n  \"entries\": [";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const DiffEntry& e = entries[i];
    std::vector<std::pair<std::string, std::string>> f = {{"name", JsonString(e.name)},
                                                          {"status", JsonString(EntryStatus(e))},
                                                          {"kind", JsonString(KindName(e.kind))},
                                                          {"a", JsonString(e.path_a)},
                                                          {"b", JsonString(e.path_b)}};
    if (e.kind == DiffEntry::Kind::kCompared) {
      const DiffResult& r = e.result;
      f.insert(f.end(), {{"pixels", std::to_string(r.pixels)},
                         {"failing_pixels", std::to_string(r.failing_pixels)},
                         {"failing_percent", Number(r.failing_percent)},
                         {"warning_pixels", std::to_string(r.warning_pixels)},
                         {"warning_percent", Number(r.warning_percent)},
                         {"aa_pixels", std::to_string(r.aa_pixels)},
                         {"max_error", Number(r.max_error)},
                         {"mean_error", Number(r.mean_error)},
                         {"worst_x", std::to_string(r.worst_x)},
                         {"worst_y", std::to_string(r.worst_y)}});
    }
    if (!e.note.empty()) f.emplace_back("note", JsonString(e.note));
    json += std::string(i == 0 ? "\n" : ",\n") + "    {" + JsonFields(f) + "}";
  }
  return json + (entries.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

void WriteHtmlReport(const std::string& report_dir, const std::string& title, const std::string& label_a,
                     const std::string& label_b, const std::vector<DiffEntry>& entries, const DiffOptions& options) {
  CreateDirectories(report_dir);
  const fs::path images = fs::path(report_dir) / "images";
  std::error_code ec;
  fs::remove_all(images, ec);
  if (ec) throw InputError(SourceLoc{images.string(), 0, 0}, "cannot empty the report's images folder: " + ec.message());
  CreateDirectories(images.string());
  long long failed = 0, warned = 0;
  for (const DiffEntry& e : entries) failed += e.failed() ? 1 : 0, warned += e.warned() ? 1 : 0;
  const long long unreadable = UnreadableCount(entries);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + HtmlEscape(title) +
      "</title>\n<style>\n"
      "body { font-family: sans-serif; margin: 1.5em; }\n"
      "table { border-collapse: collapse; }\n"
      "td, th { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }\n"
      ".fail, .error { color: #b00; font-weight: bold; } .warn { color: #b60; } .pass { color: #070; }\n"
      "figure { display: inline-block; margin: 0.3em; } img { max-width: 640px; border: 1px solid #888; }\n"
      "</style>\n</head>\n<body>\n<h1>" + HtmlEscape(title) + "</h1>\n<p>A: " + HtmlEscape(label_a) +
      "<br>B: " + HtmlEscape(label_b) + "</p>\n<p class=\"" + ResultName(entries) + "\">" +
      CountText(static_cast<long long>(entries.size()), "image") + ": " + std::to_string(failed) + " failing, " +
      std::to_string(warned) + " with warnings" + (unreadable > 0 ? ", " + std::to_string(unreadable) + " unreadable" : "") +
      "</p>\n";
  html += "<table>\n<tr><th>image</th><th>status</th><th>result</th></tr>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const DiffEntry& e = entries[i];
    const std::string status = EntryStatus(e);
    const bool shown = !e.png_a.empty() || !e.png_b.empty();
    const std::string name = shown ? "<a href=\"#e" + std::to_string(i) + "\">" + HtmlEscape(e.name) + "</a>" : HtmlEscape(e.name);
    html += "<tr><td>" + name + "</td><td class=\"" + status + "\">" + status + "</td><td>" +
            HtmlEscape(EntryLine(e, options)) + "</td></tr>\n";
  }
  html += "</table>\n";
  // each failing or warning pair side by side with its diff picture; the copies are named by the
  // entry's index, so no file name needs escaping in a URL
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const DiffEntry& e = entries[i];
    if (e.png_a.empty() && e.png_b.empty()) continue;
    char stem[32];
    std::snprintf(stem, sizeof stem, "%04zu", i);
    html += "<h2 id=\"e" + std::to_string(i) + "\" class=\"" + EntryStatus(e) + "\">" + HtmlEscape(e.name) + "</h2>\n<p>" +
            HtmlEscape(EntryLine(e, options)) + "</p>\n";
    const std::pair<const char*, const std::vector<std::uint8_t>*> pictures[] = {
        {"a", &e.png_a}, {"b", &e.png_b}, {"diff", &e.png_diff}};
    for (const auto& [suffix, bytes] : pictures) {
      if (bytes->empty()) continue;
      const std::string file = std::string("images/") + stem + "_" + suffix + ".png";
      WriteFileAtomically((fs::path(report_dir) / file).string(), *bytes);
      const std::string caption = std::string(suffix) == "a"   ? "A: " + e.path_a
                                  : std::string(suffix) == "b" ? "B: " + e.path_b
                                                               : std::string("differences (red fail, orange warn, yellow anti-aliased) over A");
      html += "<figure><img src=\"" + file + "\" alt=\"" + HtmlEscape(caption) + "\"><figcaption>" + HtmlEscape(caption) +
              "</figcaption></figure>\n";
    }
  }
  html += "</body>\n</html>\n";
  WriteFileAtomically((fs::path(report_dir) / "index.html").string(), std::vector<std::uint8_t>(html.begin(), html.end()));
}

}  // namespace unfurl
