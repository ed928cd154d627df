// Golden-image suites for render: figures against references by name, alternates per renderer,
// the report, and the references and their record rewritten only on --update-golden.
#include "app/golden.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>

#include "app/cli.h"
#include "app/diff_report.h"
#include "core/count_text.h"
#include "core/error.h"
#include "image/png.h"
#include "output/file_writer.h"

namespace unfurl {

namespace fs = std::filesystem;

namespace {

const char kRecordName[] = "golden.json";

std::vector<OptionSpec> GoldenSpecs() {
  std::vector<OptionSpec> specs = DiffOptionSpecs();
  specs.insert(specs.end(), {{"--compare", true, ""}, {"--update-golden", false, ""}, {"--add-alternate", false, ""}});
  return specs;
}

// the PNG file names directly in dir, sorted; none when dir does not exist
std::vector<std::string> TopLevelPngs(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file(ec) && e.path().extension() == ".png") names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// N when name is stem_N.png (N a positive whole number), else 0
int AlternateIndex(const std::string& name, const std::string& stem) {
  const std::string prefix = stem + "_";
  if (name.size() <= prefix.size() + 4 || name.rfind(prefix, 0) != 0 || name.substr(name.size() - 4) != ".png") return 0;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 4);
  if (digits.empty() || digits.size() > 6 || digits[0] == '0' ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return 0;
  }
  return std::stoi(digits);
}

struct Record {
  std::string unfurl, renderer, size;
};

// golden.json: one reference a line, {"path": ..., "unfurl": ..., "renderer": ..., "size": ...}
std::map<std::string, Record> ReadRecord(const std::string& path) {
  std::map<std::string, Record> records;
  std::error_code ec;
  if (!fs::exists(path, ec)) return records;
  const std::vector<std::uint8_t> bytes = ReadFileBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const std::string name = JsonStringField(line, "path");
    if (!name.empty()) {
      records[name] = {JsonStringField(line, "unfurl"), JsonStringField(line, "renderer"), JsonStringField(line, "size")};
    }
    start = end + 1;
  }
  return records;
}

void WriteRecord(const std::string& path, const std::map<std::string, Record>& records) {
  std::string json =
      "{\n  \"note\": \"references for unfurl render --compare, written by --update-golden; each with the "
      "renderer and unfurl version that drew it\",\n  \"files\": [";
  bool first = true;
  for (const auto& [name, r] : records) {
    json += std::string(first ? "\n" : ",\n") + "    {" +
            JsonFields({{"path", JsonString(name)}, {"unfurl", JsonString(r.unfurl)},
                        {"renderer", JsonString(r.renderer)}, {"size", JsonString(r.size)}}) +
            "}";
    first = false;
  }
  json += first ? "]\n}\n" : "\n  ]\n}\n";
  WriteFileAtomically(path, std::vector<std::uint8_t>(json.begin(), json.end()));
}

}  // namespace

GoldenRequest TakeGoldenOptions(std::vector<std::string>* args) {
  const std::vector<OptionSpec> specs = GoldenSpecs();
  std::vector<std::string> taken, rest;
  for (std::size_t i = 0; i < args->size(); ++i) {
    const std::string& word = (*args)[i];
    const std::string name = word.substr(0, word.find('='));
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == name; });
    if (spec == specs.end() || word.rfind("--", 0) != 0) {
      rest.push_back(word);
      continue;
    }
    taken.push_back(word);
    if (spec->takes_value && word.find('=') == std::string::npos && i + 1 < args->size()) taken.push_back((*args)[++i]);
  }
  *args = rest;
  GoldenRequest request;
  if (taken.empty()) return request;
  const ParsedArgs parsed = ParseArgs(taken, specs, "render");
  request.golden_dir = parsed.Get("--compare");
  request.update = parsed.Has("--update-golden");
  request.add_alternate = parsed.Has("--add-alternate");
  if (!parsed.Has("--compare")) {
    throw InputError("'" + taken.front().substr(0, taken.front().find('=')) +
                     "' applies to --compare GOLDEN_DIR only (unfurl render --help)");
  }
  if (request.golden_dir.empty()) throw InputError("--compare: expected a folder of reference images, got ''");
  if (request.add_alternate && !request.update) throw InputError("--add-alternate: goes with --update-golden");
  request.diff = ReadDiffOptions(parsed);
  std::error_code ec;
  if (!request.update && !fs::is_directory(request.golden_dir, ec)) {
    throw InputError(SourceLoc{request.golden_dir, 0, 0},
                     "no such folder of reference images (--update-golden creates it)");
  }
  return request;
}

int CompareWithGolden(const GoldenRequest& request, const std::string& out_root, const std::vector<std::string>& figures,
                      bool all_views, const std::string& renderer, const std::string& size) {
  const std::string& golden = request.golden_dir;
  if (figures.empty()) {
    throw InputError("--compare: this render drew no figures (only the part of a render that holds frame 0 "
                     "draws them: --frames 0:B or --shard 0/N)");
  }
  const std::vector<std::string> references = TopLevelPngs(golden);
  std::set<std::string> stems;
  for (const std::string& f : figures) stems.insert(fs::path(f).stem().string());
  std::set<std::string> claimed;
  std::vector<DiffEntry> entries;
  struct Update {
    std::string name;  // the reference file to write
    std::string figure;
  };
  std::vector<Update> updates;
  for (const std::string& figure : figures) {
    const std::string stem = fs::path(figure).stem().string();
    const std::string name = stem + ".png";
    const std::string rendered_path = (fs::path(out_root) / figure).string();
    // the references of this figure: name.png, then name_1.png, name_2.png... (a name_N that is
    // itself a figure's name belongs to that figure)
    std::vector<std::pair<int, std::string>> refs;
    for (const std::string& r : references) {
      const int n = r == name ? 0 : AlternateIndex(r, stem);
      if ((r == name || n > 0) && (n == 0 || stems.count(r.substr(0, r.size() - 4)) == 0)) refs.emplace_back(n, r);
    }
    std::sort(refs.begin(), refs.end());
    const Image rendered = ReadPng(rendered_path);
    DiffEntry best;
    bool have_best = false;
    for (const auto& [n, r] : refs) {
      claimed.insert(r);
      const std::string ref_path = (fs::path(golden) / r).string();
      DiffEntry e = CompareEntry(name, ref_path, ReadPng(ref_path), rendered_path, rendered, request.diff);
      const bool better = !have_best || (!e.failed() && best.failed()) ||
                          (e.failed() == best.failed() && e.kind == DiffEntry::Kind::kCompared &&
                           (best.kind != DiffEntry::Kind::kCompared || e.result.failing_pixels < best.result.failing_pixels));
      if (better) best = std::move(e), have_best = true;
      if (!best.failed()) break;
    }
    if (!have_best) {
      // A is the references, B the render: a figure with no reference is in B only
      best.name = name;
      best.kind = DiffEntry::Kind::kExtra;
      best.path_b = rendered_path;
      best.png_b = EncodePng(rendered);
      best.note = "no reference " + (fs::path(golden) / name).string() + "; --update-golden writes it";
    } else if (refs.size() > 1) {
      std::string list;
      for (const auto& [n, r] : refs) list += (list.empty() ? "" : ", ") + r;
      best.note = "references " + list + "; closest " + fs::path(best.path_a).filename().string();
    }
    if (best.failed()) {
      std::string target = name;
      if (request.add_alternate && !refs.empty()) target = stem + "_" + std::to_string(refs.back().first + 1) + ".png";
      updates.push_back({target, rendered_path});
    }
    entries.push_back(std::move(best));
  }
  // references that no figure of this render claims
  std::vector<std::string> orphans;
  for (const std::string& r : references) {
    if (claimed.count(r) || !all_views) continue;
    orphans.push_back(r);
    DiffEntry e;
    e.name = r;
    e.kind = DiffEntry::Kind::kMissing;
    e.path_a = (fs::path(golden) / r).string();
    e.png_a = EncodePng(ReadPng(e.path_a));
    e.note = "a reference with no figure in this render; --update-golden removes it";
    entries.push_back(std::move(e));
  }
  const std::string report = (fs::path(out_root) / "compare").string();
  WriteHtmlReport(report, "unfurl render --compare " + golden, "references in " + golden,
                  "rendered in " + (fs::path(out_root) / "figures").string(), entries, request.diff);
  const std::string index = (fs::path(report) / "index.html").string();
  if (request.update) {
    CreateDirectories(golden);
    const std::string record_path = (fs::path(golden) / kRecordName).string();
    std::map<std::string, Record> records = ReadRecord(record_path);
    PngOptions small;
    small.compression_level = 9;
    small.filter_none = false;
    for (const Update& u : updates) {
      WriteFileAtomically((fs::path(golden) / u.name).string(), EncodePng(ReadPng(u.figure), small));
      records[u.name] = {UNFURL_VERSION, renderer, size};
      if (!request.quiet) std::printf("golden: wrote %s\n", (fs::path(golden) / u.name).string().c_str());
    }
    for (const std::string& r : orphans) {
      std::error_code ec;
      fs::remove(fs::path(golden) / r, ec);
      if (ec) throw InputError(SourceLoc{(fs::path(golden) / r).string(), 0, 0}, "cannot remove: " + ec.message());
      records.erase(r);
      if (!request.quiet) std::printf("golden: removed %s (no such figure)\n", (fs::path(golden) / r).string().c_str());
    }
    // the record lists the references on disk, and no others
    for (auto it = records.begin(); it != records.end();) {
      std::error_code ec;
      it = fs::exists(fs::path(golden) / it->first, ec) ? std::next(it) : records.erase(it);
    }
    WriteRecord(record_path, records);
    if (!request.quiet) {
      std::printf("golden: %s, %s written, %zu removed, %zu unchanged: %s\n", CountText(figures.size(), "figure").c_str(),
                  CountText(updates.size(), "reference").c_str(), orphans.size(), figures.size() - updates.size(),
                  golden.c_str());
    }
    return 0;
  }
  long long failing = 0;
  for (const DiffEntry& e : entries) {
    if (e.failed() || e.warned()) std::printf("compare: %s\n", EntryLine(e, request.diff).c_str());
    failing += e.failed() ? 1 : 0;
  }
  if (failing > 0 || !request.quiet) {
    std::printf("compare: %s against %s: %lld failing; report %s\n", CountText(figures.size(), "figure").c_str(),
                golden.c_str(), failing, index.c_str());
  }
  return failing > 0 ? 1 : 0;
}

}  // namespace unfurl
