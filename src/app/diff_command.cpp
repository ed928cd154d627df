// `unfurl diff`: two PNGs, or two folders of PNGs matched by relative path, with idiff's tolerances
// or pixelmatch's perceptual test; a summary, a diff picture, JSON, an HTML report (docs/diff.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <system_error>

#include "app/cli.h"
#include "app/commands.h"
#include "app/diff_report.h"
#include "core/count_text.h"
#include "core/error.h"
#include "image/png.h"
#include "output/file_writer.h"

namespace unfurl {

namespace fs = std::filesystem;

namespace {

const char kDiffHelp[] =
    "usage: unfurl diff A.png B.png [tolerances] [--diff-image D.png] [--json] [--report DIR]\n"
    "       unfurl diff DIR_A DIR_B [tolerances] [--json] [--report DIR]\n"
    "\n"
    "Compares two PNGs, or every PNG of two folders matched by path (recursively; a file in one\n"
    "folder only is a failure). Tolerances, as OpenImageIO's idiff means them (docs/diff.md):\n"
    "  --fail T           a pixel fails when a channel differs by more than T (0..1, default 1/255)\n"
    "  --fail-percent P   the test fails when more than P% of pixels fail (default 0)\n"
    "  --allow-failures N up to N failing pixels pass whatever their share (default 0)\n"
    "  --hard-fail H      one pixel differing by more than H fails the test (default off)\n"
    "  --warn T, --warn-percent P, --hard-warn H   the same for warnings: reported, exit 0\n"
    "                     (default: any difference warns, as idiff's 1e-6)\n"
    "  --perceptual       pixelmatch's test instead of --fail: YIQ distance above --threshold\n"
    "                     (0..1, default 0.1), anti-aliased pixels ignored unless --include-aa\n"
    "  --alpha premultiplied|channel   colours premultiplied by alpha, and alpha (default: what\n"
    "                     a viewer sees, and what idiff compares), or every channel as stored\n"
    "Outputs: a summary line per pair on stdout (--json: one JSON document instead);\n"
    "--diff-image D.png (two files) the differences in red over a faded copy of A (-: on stdout,\n"
    "instead of the summary line); --report DIR\n"
    "an HTML report with each failing pair and its diff picture (written only when asked for).\n"
    "Exit 0 same within tolerance (or warnings only), 1 different, 2 unreadable, different sizes\n"
    "(two files) or bad options. In folders an unreadable PNG is its pair's error (on stderr, in\n"
    "the summary, JSON and report); the rest are compared, and the exit is 2.\n";

// the PNGs under dir, by path relative to it ('/'-separated), sorted; the report folder is skipped
std::vector<std::string> PngsUnder(const std::string& dir, const fs::path& skip) {
  std::vector<std::string> names;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, ec), end;
  if (ec) throw InputError(SourceLoc{dir, 0, 0}, "cannot read folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(SourceLoc{dir, 0, 0}, "cannot read folder: " + ec.message());
    if (it->is_directory(ec) && fs::weakly_canonical(it->path(), ec) == skip) {
      it.disable_recursion_pending();
      continue;
    }
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!it->is_regular_file(ec) || ext != ".png") continue;
    names.push_back(fs::relative(it->path(), dir, ec).generic_string());
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw InputError(SourceLoc{dir, 0, 0}, "no PNG files in this folder");
  return names;
}

// One file of a folder pair, read; an unreadable one (not a PNG, corrupt, cannot be opened) is that
// pair's error, not the end of the comparison: its one-line message goes to stderr now and into
// `why` ("b/x.png: not a PNG file") for the summary, JSON and report. The one catch outside main(),
// so that one bad file among many still lets the rest be compared.
std::optional<Image> ReadPair(const std::string& path, std::string* why) {
  try {
    return ReadPng(path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    *why += (why->empty() ? "" : "; ") + e.loc().ToString() + ": " + e.message();
    return std::nullopt;
  }
}

std::vector<DiffEntry> CompareFolders(const std::string& dir_a, const std::string& dir_b, const DiffOptions& options,
                                      const fs::path& skip) {
  const std::vector<std::string> a = PngsUnder(dir_a, skip);
  const std::vector<std::string> b = PngsUnder(dir_b, skip);
  std::vector<std::string> all = a;
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::vector<DiffEntry> entries;
  for (const std::string& name : all) {
    const std::string path_a = (fs::path(dir_a) / name).string();
    const std::string path_b = (fs::path(dir_b) / name).string();
    const bool in_a = std::binary_search(a.begin(), a.end(), name);
    const bool in_b = std::binary_search(b.begin(), b.end(), name);
    std::string why;
    const std::optional<Image> a_image = in_a ? ReadPair(path_a, &why) : std::nullopt;
    const std::optional<Image> b_image = in_b ? ReadPair(path_b, &why) : std::nullopt;
    if (in_a && in_b && a_image && b_image) {
      entries.push_back(CompareEntry(name, path_a, *a_image, path_b, *b_image, options));
      continue;
    }
    // a file in one folder only: a failure, shown in the report as it is; an unreadable file: its
    // pair's error, the readable one of the pair shown
    DiffEntry e;
    e.name = name;
    e.kind = !why.empty() ? DiffEntry::Kind::kUnreadable : in_a ? DiffEntry::Kind::kMissing : DiffEntry::Kind::kExtra;
    if (in_a) e.path_a = path_a;
    if (in_b) e.path_b = path_b;
    if (!why.empty() && !(in_a && in_b)) why = "only in " + (in_a ? path_a : path_b) + ", and " + why;
    e.note = why;
    if (a_image) e.png_a = EncodePng(*a_image);
    if (b_image) e.png_b = EncodePng(*b_image);
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

int RunDiff(const std::vector<std::string>& args) {
  std::vector<OptionSpec> specs = DiffOptionSpecs();
  specs.insert(specs.end(), {{"--diff-image", true, ""}, {"--json", false, ""}, {"--report", true, ""}});
  const ParsedArgs parsed = ParseArgs(args, specs, "diff");
  if (parsed.Has("--help")) {
    std::fputs(kDiffHelp, stdout);
    return 0;
  }
  if (parsed.positional.size() != 2) {
    throw InputError("'unfurl diff' needs two PNG files or two folders, got " + std::to_string(parsed.positional.size()));
  }
  const DiffOptions options = ReadDiffOptions(parsed);
  const std::string& path_a = parsed.positional[0];
  const std::string& path_b = parsed.positional[1];
  std::error_code ec;
  const bool dir_a = fs::is_directory(path_a, ec), dir_b = fs::is_directory(path_b, ec);
  if (dir_a != dir_b) {
    throw InputError(SourceLoc{dir_a ? path_b : path_a, 0, 0},
                     std::string("not a folder, while ") + (dir_a ? path_a : path_b) + " is one; compare two files or two folders");
  }
  std::vector<DiffEntry> entries;
  bool diff_on_stdout = false;
  std::string report = parsed.Get("--report");
  if (dir_a) {
    if (parsed.Has("--diff-image")) {
      throw InputError("--diff-image is for two files; with folders the diff pictures go in the --report folder");
    }
    entries = CompareFolders(path_a, path_b, options, report.empty() ? fs::path() : fs::weakly_canonical(report, ec));
  } else {
    const Image a = ReadPng(path_a);
    const Image b = ReadPng(path_b);
    if (a.width != b.width || a.height != b.height) {
      throw InputError(SourceLoc{path_b, 0, 0}, "image is " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                                                    ", " + path_a + " is " + std::to_string(a.width) + "x" +
                                                    std::to_string(a.height));
    }
    entries.push_back(CompareEntry(fs::path(path_b).filename().string(), path_a, a, path_b, b, options));
    if (parsed.Has("--diff-image")) {
      if (NamesStandardOutput(parsed.Get("--diff-image")) && parsed.Has("--json")) {
        throw InputError("--diff-image " + parsed.Get("--diff-image") +
                         " and --json would both go to standard output; write the image to a file");
      }
      // --diff-image - (or /dev/stdout): the PNG alone on standard output, the verdict the exit code
      diff_on_stdout = WriteOutputFile(parsed.Get("--diff-image"), EncodePng(MakeDiffImage(a, b, options))) ==
                       WrittenTo::kStdout;
    }
  }
  if (!report.empty()) WriteHtmlReport(report, "unfurl diff " + path_a + " " + path_b, path_a, path_b, entries, options);
  const DiffVerdict verdict = OverallVerdict(entries);
  if (diff_on_stdout) return verdict == DiffVerdict::kFail ? 1 : 0;  // nothing else on standard output
  if (parsed.Has("--json")) {
    std::fputs(DiffJson(entries, options).c_str(), stdout);
  } else if (!dir_a) {
    const DiffEntry& e = entries.front();
    const char* word = e.failed() ? "FAIL" : e.warned() ? "WARN" : "PASS";
    std::printf("%s: %s\n", word, e.result.Summary(options).c_str());
  } else {
    long long failed = 0;
    for (const DiffEntry& e : entries) {
      if (e.failed() || e.warned()) std::printf("%s\n", EntryLine(e, options).c_str());
      failed += e.failed() ? 1 : 0;
    }
    const long long unreadable = UnreadableCount(entries);
    const char* word = unreadable > 0                    ? "ERROR"
                       : verdict == DiffVerdict::kFail ? "FAIL"
                       : verdict == DiffVerdict::kWarn ? "WARN"
                                                       : "PASS";
    std::printf("%s: %s compared, %lld failing%s%s\n", word, CountText(static_cast<long long>(entries.size()), "image").c_str(),
                failed, unreadable > 0 ? (" (" + std::to_string(unreadable) + " unreadable)").c_str() : "",
                report.empty() ? "" : ("; report " + (fs::path(report) / "index.html").string()).c_str());
  }
  // an unreadable image is bad input: it wins over a difference
  if (UnreadableCount(entries) > 0) return 2;
  return verdict == DiffVerdict::kFail ? 1 : 0;
}

}  // namespace unfurl
