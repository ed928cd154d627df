// The scene parser: TOML (toml++) to SceneDesc, with every value's location kept and every
// key, type and range checked. toml++ appears in this file only.
#include "scene/scene_parser.h"

#include "core/suggest.h"
#include "scene/scene_limits.h"

#include <toml++/toml.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <sys/stat.h>

namespace unfurl {
namespace {

using Names = std::vector<std::string_view>;

template <typename List>
Names ToNames(const List& list) {
  return Names(list.begin(), list.end());
}

// the valid name nearest to `word` (core/suggest.h), or nothing when none is a likely typo
std::optional<std::string_view> Nearest(std::string_view word, const Names& candidates) {
  const std::string nearest = NearestName(word, candidates);
  if (nearest.empty()) return std::nullopt;
  for (std::string_view candidate : candidates) {
    if (candidate == nearest) return candidate;
  }
  return std::nullopt;
}

std::string Join(const Names& names) {
  std::string s;
  for (std::string_view name : names) {
    if (!s.empty()) s += ", ";
    s += name;
  }
  return s;
}

// shortest text that reads back as the same double: -60, 0.1, 0.5715, 1e+20
std::string FormatNumber(double value) {
  char buffer[64];
  if (std::isfinite(value) && std::abs(value) < 1e15 && value == std::round(value)) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value + 0.0);  // + 0.0 turns -0 into 0
    return buffer;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

bool IsSafeName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '-';
  });
}

// the file's stem with any unsafe character replaced, so a default name is always a safe folder
std::string DefaultSceneName(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  for (char& c : stem) {
    if (!IsSafeName(std::string(1, c))) c = '_';
  }
  if (stem.size() > kMaxNameLength) stem.resize(kMaxNameLength);
  return IsSafeName(stem) ? stem : "scene";
}

[[noreturn]] void Fail(const SourceLoc& loc, const std::string& message) {
  throw InputError(loc, message);
}

[[noreturn]] void CannotOpen(const std::string& path) {
  Fail(SourceLoc{path, 0, 0}, std::string("cannot open scene file: ") + std::strerror(errno));
}

// whether a comes before b in the file
bool EarlierInFile(const toml::source_region& a, const toml::source_region& b) {
  return std::make_pair(a.begin.line, a.begin.column) <
         std::make_pair(b.begin.line, b.begin.column);
}

SourceLoc LocOf(const std::string& path, const toml::source_region& region) {
  return SourceLoc{path, static_cast<int>(region.begin.line),
                   static_cast<int>(region.begin.column)};
}

// "'frame_at' has 200000 entries; at most 100 are allowed" unless `count` is within `limit`
void RequireCount(const SourceLoc& loc, const std::string& what, std::size_t count, std::size_t limit) {
  if (count <= limit) return;
  Fail(loc, what + " has " + std::to_string(count) + " entries; at most " + std::to_string(limit) + " are allowed");
}

// "'title' is 5000 characters long; at most 4096 are allowed" unless `text` is within `limit`
void RequireLength(const SourceLoc& loc, std::string_view key, const std::string& text, std::size_t limit,
                   std::string_view why = "") {
  if (text.size() <= limit) return;
  Fail(loc, "'" + std::string(key) + "' is " + std::to_string(text.size()) + " characters long; at most " +
                std::to_string(limit) + " are allowed" + std::string(why));
}

// a name that becomes part of file names must leave room for what unfurl adds (scene/scene_limits.h)
void RequireNameLength(const Param<std::string>& p) {
  RequireLength(p.loc, "name", p.value, kMaxNameLength, " (it names files such as frames/<name>_NNNNN.png)");
}

// the most entries the array `key` may hold
std::size_t ListLimit(std::string_view key) {
  if (key == "frame_at") return kMaxFrameAt;
  if (key == "keyframe") return kMaxKeyframes;
  return kMaxListLength;
}

// Reads the keys of one TOML table (possibly absent: then every key takes its default, located
// at `loc`). Each accessor checks the value's type; range checks are the caller's.
class TableReader {
 public:
  TableReader(const std::string& path, const toml::table* table, std::string label, SourceLoc loc,
              Names keys)
      : path_(path),
        table_(table),
        label_(std::move(label)),
        loc_(std::move(loc)),
        keys_(std::move(keys)) {}

  const SourceLoc& loc() const { return loc_; }

  // Throws for the first key, in file order, that this table does not have.
  void RejectUnknownKeys() const {
    if (table_ == nullptr) return;
    const toml::key* first = nullptr;
    for (auto&& [key, node] : *table_) {
      if (std::find(keys_.begin(), keys_.end(), key.str()) != keys_.end()) continue;
      if (first == nullptr || EarlierInFile(key.source(), first->source())) first = &key;
    }
    if (first == nullptr) return;
    std::string message = "unknown key '" + std::string(first->str()) + "' in " + label_;
    if (std::optional<std::string_view> near = Nearest(first->str(), keys_)) {
      message += "; did you mean '" + std::string(*near) + "'?";
    } else {
      message += "; valid keys: " + Join(keys_);
    }
    Fail(LocOf(path_, first->source()), message);
  }

  bool Has(std::string_view key) const { return Find(key) != nullptr; }

  // The tables of the array of tables `key` ([[<label>.key]]), in file order; none when absent.
  std::vector<const toml::table*> Tables(std::string_view key, const std::string& header) const {
    std::vector<const toml::table*> tables;
    const toml::node* node = Find(key);
    if (node == nullptr) return tables;
    const toml::array* array = node->as_array();
    if (array == nullptr) Fail(Loc(*node), Quoted(key) + " must be an array of tables (" + header + ")");
    RequireCount(Loc(*node), header, array->size(), ListLimit(key));
    for (const toml::node& element : *array) {
      if (!element.is_table()) Fail(Loc(element), Quoted(key) + " must be an array of tables (" + header + ")");
      tables.push_back(element.as_table());
    }
    return tables;
  }

  // A finite number; integers are accepted.
  Param<double> Number(std::string_view key, double fallback) const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {fallback, loc_};
    if (!node->is_number()) Fail(Loc(*node), Quoted(key) + " must be a number");
    const double value = node->value<double>().value_or(0.0);
    if (!std::isfinite(value)) {
      Fail(Loc(*node), Quoted(key) + " must be a finite number, got " + FormatNumber(value));
    }
    return {value, Loc(*node)};
  }

  // An integer; floats are refused, even 8.0.
  Param<int64_t> Integer64(std::string_view key, int64_t fallback) const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {fallback, loc_};
    if (!node->is_integer()) Fail(Loc(*node), Quoted(key) + " must be an integer");
    return {node->value<int64_t>().value_or(0), Loc(*node)};
  }

  // An integer in [lo, hi].
  Param<int> Integer(std::string_view key, int fallback, int lo, int hi) const {
    const Param<int64_t> p = Integer64(key, fallback);
    if (p.value < lo || p.value > hi) {
      Fail(p.loc, Quoted(key) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "], got " + std::to_string(p.value));
    }
    return {static_cast<int>(p.value), p.loc};
  }

  // an array of finite numbers (may be empty); absent: empty
  Param<std::vector<double>> Numbers(std::string_view key) const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {{}, loc_};
    const toml::array* array = node->as_array();
    if (array == nullptr) Fail(Loc(*node), Quoted(key) + " must be an array of numbers");
    RequireCount(Loc(*node), Quoted(key), array->size(), ListLimit(key));
    std::vector<double> values;
    for (const toml::node& element : *array) {
      const std::optional<double> v = element.value<double>();
      if (!v || !std::isfinite(*v)) Fail(Loc(element), Quoted(key) + " must be an array of finite numbers");
      values.push_back(*v);
    }
    return {values, Loc(*node)};
  }

  // an array of non-empty strings (may be empty), each at most `max_length` long (`why` says
  // why, in the message); absent: empty
  Param<std::vector<std::string>> Strings(std::string_view key, std::size_t max_length = kMaxStringLength,
                                          std::string_view why = "") const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {{}, loc_};
    const toml::array* array = node->as_array();
    if (array == nullptr) Fail(Loc(*node), Quoted(key) + " must be an array of strings");
    RequireCount(Loc(*node), Quoted(key), array->size(), ListLimit(key));
    std::vector<std::string> values;
    for (const toml::node& element : *array) {
      const std::optional<std::string> v = element.value<std::string>();
      if (!v || v->empty()) Fail(Loc(element), Quoted(key) + " must be an array of non-empty strings");
      RequireLength(Loc(element), key, *v, max_length, why);
      values.push_back(*v);
    }
    return {values, Loc(*node)};
  }

  // an array of non-empty strings, each kept with its own location; absent: none
  std::vector<Param<std::string>> LocatedStrings(std::string_view key) const {
    std::vector<Param<std::string>> values;
    const toml::node* node = Find(key);
    if (node == nullptr) return values;
    const toml::array* array = node->as_array();
    if (array == nullptr) Fail(Loc(*node), Quoted(key) + " must be an array of strings");
    RequireCount(Loc(*node), Quoted(key), array->size(), ListLimit(key));
    for (const toml::node& element : *array) {
      const std::optional<std::string> v = element.value<std::string>();
      if (!v || v->empty()) Fail(Loc(element), Quoted(key) + " must be an array of non-empty strings");
      RequireLength(Loc(element), key, *v, kMaxStringLength);
      values.push_back({*v, Loc(element)});
    }
    return values;
  }

  // an array of integers in [lo, hi], each kept with its own location; absent: none
  std::vector<Param<int>> LocatedIntegers(std::string_view key, int lo, int hi) const {
    std::vector<Param<int>> values;
    const toml::node* node = Find(key);
    if (node == nullptr) return values;
    const toml::array* array = node->as_array();
    if (array == nullptr) Fail(Loc(*node), Quoted(key) + " must be an array of integers");
    RequireCount(Loc(*node), Quoted(key), array->size(), ListLimit(key));
    for (const toml::node& element : *array) {
      if (!element.is_integer()) Fail(Loc(element), Quoted(key) + " must be an array of integers");
      const int64_t v = element.value<int64_t>().value_or(0);
      if (v < lo || v > hi) {
        Fail(Loc(element), Quoted(key) + " must hold integers in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "], got " + std::to_string(v));
      }
      values.push_back({static_cast<int>(v), Loc(element)});
    }
    return values;
  }

  // an array of numbers in [lo, hi], each kept with its own location; absent: none
  std::vector<Param<double>> LocatedNumbers(std::string_view key, double lo, double hi) const {
    std::vector<Param<double>> values;
    const toml::node* node = Find(key);
    if (node == nullptr) return values;
    const toml::array* array = node->as_array();
    if (array == nullptr) Fail(Loc(*node), Quoted(key) + " must be an array of numbers");
    RequireCount(Loc(*node), Quoted(key), array->size(), ListLimit(key));
    for (const toml::node& element : *array) {
      const std::optional<double> v = element.value<double>();
      if (!element.is_number() || !v) Fail(Loc(element), Quoted(key) + " must be an array of numbers");
      if (!(*v >= lo && *v <= hi)) {
        Fail(Loc(element), Quoted(key) + " must hold numbers in [" + FormatNumber(lo) + ", " + FormatNumber(hi) +
                               "], got " + FormatNumber(*v));
      }
      values.push_back({*v, Loc(element)});
    }
    return values;
  }

  // an inline table of names, each with an array of integers in [lo, hi]: { "a" = [0, 1] }, every
  // name and value kept with its location; absent: none
  std::vector<ViewDesc::PartRibs> LocatedIntegerTable(std::string_view key, int lo, int hi) const {
    std::vector<ViewDesc::PartRibs> entries;
    const toml::node* node = Find(key);
    if (node == nullptr) return entries;
    const toml::table* table = node->as_table();
    if (table == nullptr) Fail(Loc(*node), Quoted(key) + " must be a table of names and arrays of integers");
    RequireCount(Loc(*node), Quoted(key), table->size(), ListLimit(key));
    for (auto&& [name, value] : *table) {
      ViewDesc::PartRibs entry;
      entry.name = {std::string(name.str()), LocOf(path_, name.source())};
      RequireLength(entry.name.loc, key, entry.name.value, kMaxStringLength);
      const toml::array* array = value.as_array();
      if (array == nullptr) Fail(Loc(value), Quoted(key) + ": '" + entry.name.value + "' must be an array of integers");
      RequireCount(Loc(value), Quoted(key) + ": '" + entry.name.value + "'", array->size(), ListLimit(key));
      for (const toml::node& element : *array) {
        if (!element.is_integer()) {
          Fail(Loc(element), Quoted(key) + ": '" + entry.name.value + "' must be an array of integers");
        }
        const int64_t v = element.value<int64_t>().value_or(0);
        if (v < lo || v > hi) {
          Fail(Loc(element), Quoted(key) + ": '" + entry.name.value + "' must hold integers in [" + std::to_string(lo) +
                                 ", " + std::to_string(hi) + "], got " + std::to_string(v));
        }
        entry.ribs.push_back({static_cast<int>(v), Loc(element)});
      }
      entries.push_back(std::move(entry));
    }
    // in file order, as every other list
    std::sort(entries.begin(), entries.end(), [](const ViewDesc::PartRibs& a, const ViewDesc::PartRibs& b) {
      return std::make_pair(a.name.loc.line, a.name.loc.column) < std::make_pair(b.name.loc.line, b.name.loc.column);
    });
    return entries;
  }

  // where `key` is written; the table's location when absent
  SourceLoc KeyLoc(std::string_view key) const {
    const toml::node* node = Find(key);
    return node == nullptr ? loc_ : Loc(*node);
  }

  // a point or direction, each component within kMaxCoordinateMm
  Param<Eigen::Vector3d> Coordinates(std::string_view key, const Eigen::Vector3d& fallback) const {
    return Vector3(key, fallback, false, kMaxCoordinateMm);
  }

  Param<bool> Boolean(std::string_view key, bool fallback) const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {fallback, loc_};
    if (!node->is_boolean()) Fail(Loc(*node), Quoted(key) + " must be true or false");
    return {node->value<bool>().value_or(fallback), Loc(*node)};
  }

  Param<std::string> String(std::string_view key, const std::string& fallback) const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {fallback, loc_};
    if (!node->is_string()) Fail(Loc(*node), Quoted(key) + " must be a string");
    Param<std::string> p{node->value<std::string>().value_or(""), Loc(*node)};
    RequireLength(p.loc, key, p.value, kMaxStringLength);
    return p;
  }

  // A non-empty string that must be present.
  Param<std::string> RequiredString(std::string_view key) const {
    if (!Has(key)) Fail(loc_, "missing required key " + Quoted(key) + " in " + label_);
    Param<std::string> p = String(key, "");
    if (p.value.empty()) Fail(p.loc, Quoted(key) + " must not be empty");
    return p;
  }

  // An array of exactly three finite numbers; with `unit_range`, each in [0, 1] (a colour); each
  // within [-limit, limit] (scene/scene_limits.h: a coordinate or an angle a render can use).
  Param<Eigen::Vector3d> Vector3(std::string_view key, const Eigen::Vector3d& fallback, bool unit_range,
                                 double limit = std::numeric_limits<double>::infinity()) const {
    const toml::node* node = Find(key);
    if (node == nullptr) return {fallback, loc_};
    const toml::array* array = node->as_array();
    if (array == nullptr || array->size() != 3) {
      Fail(Loc(*node), Quoted(key) + " must be an array of 3 numbers");
    }
    Eigen::Vector3d v;
    for (size_t i = 0; i < 3; ++i) {
      const toml::node& element = (*array)[i];
      if (!element.is_number()) Fail(Loc(element), Quoted(key) + " must be an array of 3 numbers");
      v[static_cast<Eigen::Index>(i)] = element.value<double>().value_or(0.0);
      const double x = v[static_cast<Eigen::Index>(i)];
      if (!std::isfinite(x)) {
        Fail(Loc(element), Quoted(key) + " components must be finite, got " + FormatNumber(x));
      }
      if (unit_range && (x < 0.0 || x > 1.0)) {
        Fail(Loc(element), Quoted(key) + " components must be in [0, 1], got " + FormatNumber(x));
      }
      if (std::abs(x) > limit) {
        Fail(Loc(element), Quoted(key) + " components must be in [" + FormatNumber(-limit) + ", " +
                               FormatNumber(limit) + "], got " + FormatNumber(x));
      }
    }
    return {v, Loc(*node)};
  }

 private:
  static std::string Quoted(std::string_view key) { return "'" + std::string(key) + "'"; }

  const toml::node* Find(std::string_view key) const {
    return table_ == nullptr ? nullptr : table_->get(key);
  }
  SourceLoc Loc(const toml::node& node) const { return LocOf(path_, node.source()); }

  const std::string& path_;
  const toml::table* table_;
  std::string label_;
  SourceLoc loc_;
  Names keys_;
};

// range checks on values already read; a default always passes
void RequirePositive(const Param<double>& p, std::string_view key) {
  if (!(p.value > 0.0)) {
    Fail(p.loc, "'" + std::string(key) + "' must be positive, got " + FormatNumber(p.value));
  }
}

// a number that must be > 0 (a length, a mass), defaulted to `fallback`
Param<double> PositiveNumber(const TableReader& r, std::string_view key, double fallback) {
  Param<double> p = r.Number(key, fallback);
  RequirePositive(p, key);
  return p;
}

void RequireOpenRange(const Param<double>& p, std::string_view key, double lo, double hi) {
  if (!(p.value > lo && p.value < hi)) {
    Fail(p.loc, "'" + std::string(key) + "' must be in (" + FormatNumber(lo) + ", " +
                    FormatNumber(hi) + "), got " + FormatNumber(p.value));
  }
}

void RequireClosedRange(const Param<double>& p, std::string_view key, double lo, double hi) {
  if (!(p.value >= lo && p.value <= hi)) {
    Fail(p.loc, "'" + std::string(key) + "' must be in [" + FormatNumber(lo) + ", " +
                    FormatNumber(hi) + "], got " + FormatNumber(p.value));
  }
}

// "unknown body 'rockr'; did you mean 'rocker'?" or, with nothing near, the whole list
// a file named in the scene, resolved against the scene's folder unless absolute (lexically only)
std::string ResolveAgainst(const std::string& dir, const std::string& path) {
  const std::filesystem::path file(path);
  return file.is_absolute() ? path : (std::filesystem::path(dir) / file).lexically_normal().string();
}

// fails at `p` unless it exceeds `bound`: "'<key>' must be <relation> <other> (<bound>), got <p>"
void RequireAbove(const Param<double>& p, std::string_view key, std::string_view relation, std::string_view other,
                  double bound) {
  if (p.value > bound) return;
  Fail(p.loc, "'" + std::string(key) + "' must be " + std::string(relation) + " " + std::string(other) + " (" +
                  FormatNumber(bound) + "), got " + FormatNumber(p.value));
}

// a camera's distance as a multiple of the framed one (dolly_to, a keyframe's distance)
Param<double> DistanceScale(const TableReader& r, std::string_view key) {
  Param<double> p = PositiveNumber(r, key, 1.0);
  if (!(p.value >= kMinDistanceScale && p.value <= kMaxDistanceScale)) {
    Fail(p.loc, "'" + std::string(key) + "' must be in [" + FormatNumber(kMinDistanceScale) + ", " +
                    FormatNumber(kMaxDistanceScale) + "] (a multiple of the framed distance), got " +
                    FormatNumber(p.value));
  }
  return p;
}

// an angle in degrees within kMaxAngleDeg (ten turns either way)
Param<double> Angle(const TableReader& r, std::string_view key, double fallback) {
  Param<double> p = r.Number(key, fallback);
  RequireClosedRange(p, key, -kMaxAngleDeg, kMaxAngleDeg);
  return p;
}

void RequireOneOf(const Param<std::string>& p, std::string_view what, const Names& names) {
  if (std::find(names.begin(), names.end(), p.value) != names.end()) return;
  std::string message = "unknown " + std::string(what) + " '" + p.value + "'";
  if (std::optional<std::string_view> near = Nearest(p.value, names)) {
    message += "; did you mean '" + std::string(*near) + "'?";
  } else {
    message += "; valid names: " + Join(names);
  }
  Fail(p.loc, message);
}

void RequireSafeName(const Param<std::string>& p, std::string_view what) {
  RequireNameLength(p);
  if (!IsSafeName(p.value)) {
    Fail(p.loc, "'name' must be a safe " + std::string(what) +
                    " name ([A-Za-z0-9_.-]+, not '.' or '..'), got '" + p.value + "'");
  }
}

// the tables of [[name]] a scene may have
std::size_t TableLimit(std::string_view name) {
  static const std::pair<std::string_view, std::size_t> kLimits[] = {
      {"view", kMaxViews},   {"composite", kMaxComposites}, {"figure", kMaxFigures},
      {"part", kMaxParts},   {"label", kMaxLabels},         {"legend", kMaxLegendEntries},
      {"ring_perturbation", kMaxRingPerturbations}};
  for (const auto& [table, limit] : kLimits) {
    if (table == name) return limit;
  }
  return kMaxListLength;
}

// Parses one scene document; holds the path that every location names.
class SceneParser {
 public:
  explicit SceneParser(const std::string& path) : path_(path) {}

  SceneDesc Parse(const toml::table& root) {
    RejectUnknownSections(root);
    SceneDesc scene;
    scene.path = path_;
    scene.dir = std::filesystem::path(path_).parent_path().string();
    if (scene.dir.empty()) scene.dir = ".";
    ParseSceneTable(root, scene);
    scene.mechanism = ParseMechanism(root);
    scene.drive = ParseDrive(root);
    scene.layout = ParseLayout(root);
    scene.load = ParseLoad(root);
    scene.rope = ParseRope(root);
    scene.ring = ParseRing(root);
    scene.release = ParseRelease(root);
    scene.reflector = ParseReflector(root, scene.dir);
    scene.render = ParseRender(root);
    // the animation's time span, which keyframes must keep within
    const bool torsion = scene.mechanism.type.value == "torsion_spring";
    const double t0 = torsion ? 0.0 : scene.drive.t_start_s.value;
    const double t1 = torsion ? scene.release.t_end_s.value : scene.drive.t_end_s.value;
    scene.views = ParseViews(root, t0, t1, scene.layout.ribs.value);
    scene.parts = ParseParts(root, scene.dir);
    CheckViewSelections(scene);
    scene.labels = ParseLabels(root, scene);
    scene.legend = ParseLegend(root);
    scene.figures = ParseFigures(root, scene);
    scene.composites = ParseComposites(root, scene);
    const bool release = scene.mechanism.type.value == "torsion_spring";
    for (const PartDesc& part : scene.parts) {
      const bool release_body = part.body.value.rfind("release_", 0) == 0;
      if (release_body != release && part.body.value != "hub") {
        Fail(part.body.loc, "body '" + part.body.value + "' does not belong to a " + scene.mechanism.type.value +
                                " mechanism" + (release ? " (it has hub, release_bay, release_rib, release_spring)" : ""));
      }
      if (part.body.value.rfind("ring_", 0) == 0 && !scene.ring.present) {
        Fail(part.body.loc, "body '" + part.body.value + "' belongs to the seven-bar ring: add a [ring] table");
      }
    }
    return scene;
  }

 private:
  static inline const Names kSections = {"scene", "mechanism", "drive",   "layout", "load",
                                         "rope",  "ring",      "release", "render", "view",
                                         "part",  "ring_perturbation", "reflector", "label", "legend", "figure",
                                         "composite"};

  static bool IsArrayOfTables(std::string_view name) {
    return name == "view" || name == "part" || name == "ring_perturbation" || name == "label" ||
           name == "legend" || name == "figure" || name == "composite";
  }

  // Top-level names are tables, so the message shows them as headers: [x] or [[x]].
  void RejectUnknownSections(const toml::table& root) const {
    const toml::key* first = nullptr;
    const toml::node* first_node = nullptr;
    for (auto&& [key, node] : root) {
      if (std::find(kSections.begin(), kSections.end(), key.str()) != kSections.end()) continue;
      if (first == nullptr || EarlierInFile(key.source(), first->source())) {
        first = &key;
        first_node = &node;
      }
    }
    if (first == nullptr) return;
    const std::string name(first->str());
    const std::optional<std::string_view> near = Nearest(name, kSections);
    std::string message = first_node->is_table() || first_node->is_array_of_tables()
                              ? "unknown table " + Header(name, first_node->is_array())
                              : "unknown top-level key '" + name + "'";
    if (near) {
      message += "; did you mean " + Header(*near, IsArrayOfTables(*near)) + "?";
    } else {
      message += "; valid tables: " + Join(kSections);
    }
    Fail(LocOf(path_, first->source()), message);
  }

  static std::string Header(std::string_view name, bool array) {
    return array ? "[[" + std::string(name) + "]]" : "[" + std::string(name) + "]";
  }

  // A section's reader: located at its header, or at the file (line 0) when it is absent.
  TableReader Section(const toml::table& root, std::string_view name, Names keys) const {
    const toml::node* node = root.get(name);
    if (node != nullptr && !node->is_table()) {
      Fail(LocOf(path_, node->source()), "'" + std::string(name) + "' must be a table");
    }
    const toml::table* table = node == nullptr ? nullptr : node->as_table();
    SourceLoc loc = table == nullptr ? SourceLoc{path_, 0, 0} : LocOf(path_, table->source());
    return TableReader(path_, table, Header(name, false), loc, std::move(keys));
  }

  // The tables of [[name]], in file order; none when absent.
  std::vector<const toml::table*> ArrayOfTables(const toml::table& root,
                                                std::string_view name) const {
    std::vector<const toml::table*> tables;
    const toml::node* node = root.get(name);
    if (node == nullptr) return tables;
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      Fail(LocOf(path_, node->source()),
           "'" + std::string(name) + "' must be an array of tables (" + Header(name, true) + ")");
    }
    // blamed at the first table past the limit
    const std::size_t limit = TableLimit(name);
    if (array->size() > limit) {
      Fail(LocOf(path_, (*array)[limit].source()), "the scene has " + std::to_string(array->size()) + " " +
                                                       Header(name, true) + " tables; at most " +
                                                       std::to_string(limit) + " are allowed");
    }
    for (const toml::node& element : *array) {
      if (!element.is_table()) {
        Fail(LocOf(path_, element.source()),
             "'" + std::string(name) + "' must be an array of tables (" + Header(name, true) + ")");
      }
      tables.push_back(element.as_table());
    }
    return tables;
  }

  void ParseSceneTable(const toml::table& root, SceneDesc& scene) const {
    TableReader r = Section(root, "scene", {"name", "title"});
    r.RejectUnknownKeys();
    scene.name = r.String("name", DefaultSceneName(path_));
    RequireSafeName(scene.name, "folder");
    scene.title = r.Has("title") ? r.String("title", "") : scene.name;
  }

  SixBarDesc ParseMechanism(const toml::table& root) const {
    TableReader r = Section(root, "mechanism",
                            {"type", "L0_mm", "L1_mm", "L2_mm", "L4_mm", "L5_mm", "C1_mm", "C2_mm",
                             "C4_mm", "gamma_deg", "branch"});
    SixBarDesc m;
    m.loc = r.loc();
    // the type first: another mechanism's keys would otherwise be reported as unknown
    m.type = r.String("type", "six_bar");
    if (m.type.value != "six_bar" && m.type.value != "torsion_spring") {
      Fail(m.type.loc, "unknown mechanism type '" + m.type.value +
                           "'; this version has: six_bar, torsion_spring");
    }
    r.RejectUnknownKeys();
    // thesis Fig. 3.2 and App. A.3
    const std::pair<Param<double> SixBarDesc::*, std::pair<std::string_view, double>> lengths[] = {
        {&SixBarDesc::L0_mm, {"L0_mm", 60.0}},  {&SixBarDesc::L1_mm, {"L1_mm", 175.0}},
        {&SixBarDesc::L2_mm, {"L2_mm", 70.0}},  {&SixBarDesc::L4_mm, {"L4_mm", 210.0}},
        {&SixBarDesc::L5_mm, {"L5_mm", 150.0}}, {&SixBarDesc::C1_mm, {"C1_mm", 70.0}},
        {&SixBarDesc::C2_mm, {"C2_mm", 130.0}}, {&SixBarDesc::C4_mm, {"C4_mm", 200.0}}};
    for (const auto& [member, key_default] : lengths) {
      m.*member = r.Number(key_default.first, key_default.second);
      RequirePositive(m.*member, key_default.first);
    }
    m.gamma_deg = r.Number("gamma_deg", 70.0);
    RequireOpenRange(m.gamma_deg, "gamma_deg", 0.0, 180.0);
    m.branch = r.String("branch", "open");
    if (m.branch.value != "open" && m.branch.value != "crossed") {
      Fail(m.branch.loc, "'branch' must be 'open' or 'crossed', got '" + m.branch.value + "'");
    }
    return m;
  }

  DriveDesc ParseDrive(const toml::table& root) const {
    TableReader r = Section(root, "drive",
                            {"driver", "theta1_start_deg", "theta1_rate_deg_s", "x_start_mm",
                             "x_rate_mm_s", "t_start_s", "t_end_s", "sample_interval_s", "profile",
                             "accel_fraction", "steps", "hold_stowed_s", "hold_deployed_s"});
    r.RejectUnknownKeys();
    // the thesis's MATLAB run: theta1 = (2*pi/40 rad/s) * t for t in [0, 8] s, sampled every 0.05 s
    DriveDesc d;
    d.loc = r.loc();
    d.driver = r.String("driver", "theta1");
    if (d.driver.value != "theta1" && d.driver.value != "x") {
      Fail(d.driver.loc, "'driver' must be 'theta1' (the crank) or 'x' (the slider), got '" +
                             d.driver.value + "'");
    }
    d.theta1_start_deg = r.Number("theta1_start_deg", 0.0);
    d.theta1_rate_deg_s = r.Number("theta1_rate_deg_s", 9.0);
    d.x_start_mm = r.Number("x_start_mm", 75.0);
    d.x_rate_mm_s = r.Number("x_rate_mm_s", 8.0);
    d.t_start_s = r.Number("t_start_s", 0.0);
    d.t_end_s = r.Number("t_end_s", 8.0);
    RequireAbove(d.t_end_s, "t_end_s", "greater than", "t_start_s", d.t_start_s.value);
    d.sample_interval_s = PositiveNumber(r, "sample_interval_s", 0.05);
    if ((d.t_end_s.value - d.t_start_s.value) / d.sample_interval_s.value > 1e6) {
      Fail(d.sample_interval_s.loc, "'sample_interval_s' gives more than a million samples");
    }
    d.profile = r.String("profile", "constant");
    const std::string& profile = d.profile.value;
    if (profile != "constant" && profile != "trapezoid" && profile != "s_curve" && profile != "stepper") {
      Fail(d.profile.loc, "'profile' must be 'constant', 'trapezoid', 's_curve' or 'stepper', got '" +
                              d.profile.value + "'");
    }
    d.accel_fraction = r.Number("accel_fraction", 0.25);
    if (!(d.accel_fraction.value > 0.0 && d.accel_fraction.value <= 0.5)) {
      Fail(d.accel_fraction.loc, "'accel_fraction' must be within (0, 0.5] (the share of the move spent speeding up, "
                                 "the same slowing down), got " + FormatNumber(d.accel_fraction.value));
    }
    d.steps = r.Integer("steps", 40, 1, 100000);
    d.hold_stowed_s = r.Number("hold_stowed_s", 0.0);
    d.hold_deployed_s = r.Number("hold_deployed_s", 0.0);
    for (const Param<double>* hold : {&d.hold_stowed_s, &d.hold_deployed_s}) {
      if (!(hold->value >= 0.0 && std::isfinite(hold->value))) {
        Fail(hold->loc, "a hold must be zero or more seconds, got " + FormatNumber(hold->value));
      }
    }
    return d;
  }

  LayoutDesc ParseLayout(const toml::table& root) const {
    TableReader r =
        Section(root, "layout", {"ribs", "p1_radius_mm", "p1_height_mm", "azimuth0_deg"});
    r.RejectUnknownKeys();
    LayoutDesc l;
    l.loc = r.loc();
    l.ribs = r.Integer("ribs", 8, 1, 64);
    l.p1_radius_mm = PositiveNumber(r, "p1_radius_mm", 270.0);
    RequireClosedRange(l.p1_radius_mm, "p1_radius_mm", 0.0, kMaxCoordinateMm);
    l.p1_height_mm = r.Number("p1_height_mm", 50.0);
    RequireClosedRange(l.p1_height_mm, "p1_height_mm", -kMaxCoordinateMm, kMaxCoordinateMm);
    l.azimuth0_deg = Angle(r, "azimuth0_deg", 0.0);
    return l;
  }

  LoadDesc ParseLoad(const toml::table& root) const {
    TableReader r = Section(root, "load",
                            {"gravity", "rib_mass_kg", "rib_cg_mm", "rib_cg_angle_deg", "g_m_s2"});
    r.RejectUnknownKeys();
    // thesis §3.5-3.6: 0.4 kg a rib, its centre of mass L7 + L8 = 612.3 mm from the hinge
    LoadDesc l;
    l.loc = r.loc();
    l.gravity = r.Boolean("gravity", true);
    l.rib_mass_kg = PositiveNumber(r, "rib_mass_kg", 0.4);
    l.rib_cg_mm = PositiveNumber(r, "rib_cg_mm", 612.3);
    l.rib_cg_angle_deg = r.Number("rib_cg_angle_deg", 0.0);
    l.g_m_s2 = PositiveNumber(r, "g_m_s2", 9.81);
    return l;
  }

  RopeDesc ParseRope(const toml::table& root) const {
    TableReader r = Section(root, "rope",
                            {"fixed_radius_mm", "fixed_pulley_radius_mm", "slider_pulley_radius_mm",
                             "slider_pulley_offset_mm", "drum_radius_mm"});
    r.RejectUnknownKeys();
    // defaults: docs/rope-pulley.md (60 deg of wrap on the slider pulleys when deployed, §3.6's
    // 3 cm drum)
    RopeDesc rope;
    rope.present = root.get("rope") != nullptr;
    rope.loc = r.loc();
    rope.fixed_radius_mm = PositiveNumber(r, "fixed_radius_mm", 234.3);
    rope.fixed_pulley_radius_mm = PositiveNumber(r, "fixed_pulley_radius_mm", 30.0);
    rope.slider_pulley_radius_mm = PositiveNumber(r, "slider_pulley_radius_mm", 10.0);
    rope.slider_pulley_offset_mm = r.Number("slider_pulley_offset_mm", 0.0);
    rope.drum_radius_mm = PositiveNumber(r, "drum_radius_mm", 30.0);
    return rope;
  }

  RingDesc ParseRing(const toml::table& root) const {
    TableReader r = Section(root, "ring",
                            {"mount_distance_mm", "mount_height_mm", "mount_offset_mm", "stroke_min_mm",
                             "stroke_max_mm", "mobility", "telescope_stages", "stage_length_mm"});
    r.RejectUnknownKeys();
    // defaults: docs/seven-bar.md
    RingDesc ring;
    ring.present = root.get("ring") != nullptr;
    ring.loc = r.loc();
    ring.mount_distance_mm = PositiveNumber(r, "mount_distance_mm", 400.0);
    ring.mount_height_mm = r.Number("mount_height_mm", 0.0);
    ring.mount_offset_mm = r.Number("mount_offset_mm", 0.0);
    ring.stroke_min_mm = PositiveNumber(r, "stroke_min_mm", 15.0);
    ring.stroke_max_mm = r.Number("stroke_max_mm", 400.0);
    if (!(ring.stroke_max_mm.value > ring.stroke_min_mm.value)) {
      Fail(ring.stroke_max_mm.loc, "'stroke_max_mm' must be greater than stroke_min_mm (" +
                                       FormatNumber(ring.stroke_min_mm.value) + "), got " +
                                       FormatNumber(ring.stroke_max_mm.value));
    }
    ring.mobility = r.Integer("mobility", 1, 0, 1000000);
    ring.telescope_stages = r.Integer("telescope_stages", 8, 2, 20);
    ring.stage_length_mm = PositiveNumber(r, "stage_length_mm", 40.0);
    const Names keys = {"joint", "kind", "direction", "amount"};
    for (const toml::table* table : ArrayOfTables(root, "ring_perturbation")) {
      TableReader t(path_, table, "[[ring_perturbation]]", LocOf(path_, table->source()), keys);
      t.RejectUnknownKeys();
      RingPerturbationDesc p;
      p.loc = t.loc();
      p.joint = t.RequiredString("joint");
      p.kind = t.String("kind", "axis_tilt");
      if (p.kind.value != "axis_tilt" && p.kind.value != "point_shift") {
        Fail(p.kind.loc, "'kind' must be 'axis_tilt' (amount in deg) or 'point_shift' (mm), got '" +
                             p.kind.value + "'");
      }
      p.direction = t.Coordinates("direction", Eigen::Vector3d::UnitX());
      if (p.direction.value.norm() == 0.0) Fail(p.direction.loc, "'direction' must not be zero");
      p.amount = t.Number("amount", 0.1);
      ring.perturbations.push_back(p);
    }
    if (!ring.perturbations.empty() && !ring.present) {
      Fail(ring.perturbations.front().loc, "[[ring_perturbation]] needs a [ring] table");
    }
    return ring;
  }

  ReleaseDesc ParseRelease(const toml::table& root) const {
    const Names keys = {"hinge_radius_mm", "hinge_height_mm", "stowed_deg", "deployed_deg", "rib_mass_kg",
                        "rib_cg_mm", "rib_inertia_kgmm2", "rib_mass_parts", "rib_densities_g_cm3", "spring_wire_mm", "spring_coil_mm", "spring_turns",
                        "spring_arm_mm", "spring_free_angle_deg", "spring_E_MPa", "damping_Nmm_s_rad",
                        "friction_Nmm", "gravity", "rope_attach_mm", "pulley_height_mm", "rope_EA_N",
                        "rope_breaking_N", "rope_offsets_mm", "motor", "motor_speed_mm_s",
                        "motor_accel_mm_s2", "motor_total_mm", "drum_radius_mm", "step_deg", "pulse_hz",
                        "t_release_s", "t_end_s", "sample_dt_s"};
    TableReader r = Section(root, "release", keys);
    r.RejectUnknownKeys();
    // thesis ch. 5 and docs/torsion-spring.md (the same defaults as torsion_release.h)
    ReleaseDesc d;
    d.loc = r.loc();
    d.hinge_radius_mm = PositiveNumber(r, "hinge_radius_mm", 60.0);
    d.hinge_height_mm = r.Number("hinge_height_mm", 80.0);
    d.stowed_deg = r.Number("stowed_deg", 90.0);
    d.deployed_deg = r.Number("deployed_deg", 0.0);
    d.rib_mass_kg = PositiveNumber(r, "rib_mass_kg", 0.214);
    d.rib_cg_mm = PositiveNumber(r, "rib_cg_mm", 120.4);
    d.rib_inertia_kgmm2 = PositiveNumber(r, "rib_inertia_kgmm2", 4136.3);
    d.rib_mass_parts = r.Strings("rib_mass_parts");
    d.rib_densities_g_cm3 = r.Numbers("rib_densities_g_cm3");
    if (d.rib_densities_g_cm3.value.size() != d.rib_mass_parts.value.size()) {
      Fail(d.rib_densities_g_cm3.value.empty() ? d.rib_mass_parts.loc : d.rib_densities_g_cm3.loc,
           "'rib_densities_g_cm3' needs one density per name in 'rib_mass_parts' (" +
               std::to_string(d.rib_mass_parts.value.size()) + "), got " +
               std::to_string(d.rib_densities_g_cm3.value.size()));
    }
    for (double density : d.rib_densities_g_cm3.value) {
      if (!(density > 0)) {
        Fail(d.rib_densities_g_cm3.loc, "'rib_densities_g_cm3' must be positive, got " + FormatNumber(density));
      }
    }
    d.spring_wire_mm = PositiveNumber(r, "spring_wire_mm", 2.0);
    d.spring_coil_mm = PositiveNumber(r, "spring_coil_mm", 27.5);
    d.spring_turns = PositiveNumber(r, "spring_turns", 4.0);
    d.spring_arm_mm = PositiveNumber(r, "spring_arm_mm", 45.0);
    d.spring_free_angle_deg = r.Number("spring_free_angle_deg", -35.0);
    d.spring_E_MPa = PositiveNumber(r, "spring_E_MPa", 200000.0);
    d.damping_Nmm_s_rad = r.Number("damping_Nmm_s_rad", 0.0);
    d.friction_Nmm = r.Number("friction_Nmm", 0.0);
    d.gravity = r.Boolean("gravity", true);
    d.rope_attach_mm = PositiveNumber(r, "rope_attach_mm", 200.0);
    d.pulley_height_mm = PositiveNumber(r, "pulley_height_mm", 250.0);
    d.rope_EA_N = PositiveNumber(r, "rope_EA_N", 1500.0);
    d.rope_breaking_N = PositiveNumber(r, "rope_breaking_N", 150.0);
    d.rope_offsets_mm = r.Numbers("rope_offsets_mm");
    d.motor = r.String("motor", "stepper");
    if (d.motor.value != "constant" && d.motor.value != "trapezoid" && d.motor.value != "stepper") {
      Fail(d.motor.loc, "'motor' must be 'constant', 'trapezoid' or 'stepper', got '" + d.motor.value + "'");
    }
    d.motor_speed_mm_s = PositiveNumber(r, "motor_speed_mm_s", 20.0);
    d.motor_accel_mm_s2 = PositiveNumber(r, "motor_accel_mm_s2", 40.0);
    d.motor_total_mm = PositiveNumber(r, "motor_total_mm", 320.0);
    d.drum_radius_mm = PositiveNumber(r, "drum_radius_mm", 30.0);
    d.step_deg = PositiveNumber(r, "step_deg", 1.8);
    d.pulse_hz = PositiveNumber(r, "pulse_hz", 20.0);
    d.t_release_s = r.Number("t_release_s", 0.0);
    d.t_end_s = PositiveNumber(r, "t_end_s", 30.0);
    d.sample_dt_s = PositiveNumber(r, "sample_dt_s", 0.01);
    RequireAbove(d.t_end_s, "t_end_s", "later than", "t_release_s", d.t_release_s.value);
    if (d.t_end_s.value / d.sample_dt_s.value > 1e6) {
      Fail(d.sample_dt_s.loc, "'sample_dt_s' gives more than a million samples");
    }
    return d;
  }

  ReflectorDesc ParseReflector(const toml::table& root, const std::string& dir) const {
    TableReader r = Section(root, "reflector",
                            {"focal_length_mm", "vertex_height_mm", "inner_radius_mm", "rim_radius_mm",
                             "edge_sample_mm", "max_pleat_amplitude_mm", "rib_half_thickness_mm", "material",
                             "frequency_GHz", "aperture_efficiency", "gore_file", "gore_index",
                             "color_by_deviation", "deviation_range_mm"});
    r.RejectUnknownKeys();
    // defaults: the thesis's 2.4 m, f = 1.6 m reflector; docs/surface-accuracy.md
    ReflectorDesc d;
    d.present = root.get("reflector") != nullptr;
    d.loc = r.loc();
    d.focal_length_mm = PositiveNumber(r, "focal_length_mm", 1600.0);
    d.vertex_height_mm = r.Number("vertex_height_mm", 0.0);
    d.inner_radius_mm = PositiveNumber(r, "inner_radius_mm", 100.0);
    d.rim_radius_mm = PositiveNumber(r, "rim_radius_mm", 1200.0);
    RequireAbove(d.rim_radius_mm, "rim_radius_mm", "larger than", "inner_radius_mm", d.inner_radius_mm.value);
    d.edge_sample_mm = PositiveNumber(r, "edge_sample_mm", 25.0);
    if ((d.rim_radius_mm.value - d.inner_radius_mm.value) / d.edge_sample_mm.value > 10000) {
      Fail(d.edge_sample_mm.loc, "'edge_sample_mm' gives more than 10000 points along a rib");
    }
    d.max_pleat_amplitude_mm = PositiveNumber(r, "max_pleat_amplitude_mm", 25.0);
    d.rib_half_thickness_mm = PositiveNumber(r, "rib_half_thickness_mm", 10.0);
    d.material = r.String("material", "gold_mesh");
    RequireOneOf(d.material, "material", ToNames(kMaterialNames));
    d.frequency_GHz = PositiveNumber(r, "frequency_GHz", 8.4);
    d.aperture_efficiency = PositiveNumber(r, "aperture_efficiency", 0.55);
    if (d.aperture_efficiency.value > 1.0) {
      Fail(d.aperture_efficiency.loc, "'aperture_efficiency' must be in (0, 1], got " +
                                          FormatNumber(d.aperture_efficiency.value));
    }
    d.gore_file = r.String("gore_file", "");
    if (!d.gore_file.value.empty()) d.gore_resolved_path = ResolveAgainst(dir, d.gore_file.value);
    d.gore_index = r.Integer("gore_index", 0, 0, 10000);
    d.color_by_deviation = r.Boolean("color_by_deviation", false);
    d.deviation_range_mm = r.Number("deviation_range_mm", 0.0);
    if (d.deviation_range_mm.value < 0) {
      Fail(d.deviation_range_mm.loc, "'deviation_range_mm' must not be negative (0: the deployed peak), got " +
                                         FormatNumber(d.deviation_range_mm.value));
    }
    return d;
  }

  RenderDesc ParseRender(const toml::table& root) const {
    TableReader r =
        Section(root, "render",
                {"width", "height", "frames", "fps", "video", "msaa", "png_level", "background_top",
                 "background_bottom"});
    r.RejectUnknownKeys();
    RenderDesc d;
    d.loc = r.loc();
    d.width = r.Integer("width", 960, kMinImageSide, kMaxImageSide);
    d.height = r.Integer("height", 540, kMinImageSide, kMaxImageSide);
    d.frames = r.Integer("frames", 24, 1, kMaxFrames);
    const Param<int64_t> msaa = r.Integer64("msaa", 4);
    if (!IsMsaaSamples(msaa.value)) {
      Fail(msaa.loc, std::string("'msaa' must be ") + kMsaaChoices + ", got " + std::to_string(msaa.value));
    }
    d.msaa = {static_cast<int>(msaa.value), msaa.loc};
    d.png_level = r.Integer("png_level", 1, 0, 9);
    d.fps = r.Number("fps", 0.0);
    if (r.Has("fps") && !(d.fps.value >= kMinFps && d.fps.value <= kMaxFps)) {
      Fail(d.fps.loc, "'fps' must be within [" + FormatNumber(kMinFps) + ", " + FormatNumber(kMaxFps) + "], got " +
                          FormatNumber(d.fps.value));
    }
    if (r.Has("fps") && r.Has("frames")) {
      Fail(d.fps.loc, "give 'frames' or 'fps', not both: with 'fps' the frames are as many as the timeline holds at it");
    }
    d.video = r.String("video", "mp4");
    if (d.video.value != "mp4" && d.video.value != "gif" && d.video.value != "none") {
      Fail(d.video.loc, "'video' must be 'mp4', 'gif' or 'none', got '" + d.video.value + "'");
    }
    d.background_top = r.Vector3("background_top", Eigen::Vector3d(0.32, 0.40, 0.52), true);
    d.background_bottom = r.Vector3("background_bottom", Eigen::Vector3d(0.86, 0.88, 0.90), true);
    return d;
  }

  ViewDesc ParseView(const TableReader& r, double t0, double t1, int ribs) const {
    r.RejectUnknownKeys();
    ViewDesc v;
    v.loc = r.loc();
    v.name = r.RequiredString("name");
    // view names become file names: frames/<view>_NNNNN.png
    RequireSafeName(v.name, "file");
    v.azimuth_deg = Angle(r, "azimuth_deg", -60.0);
    v.elevation_deg = r.Number("elevation_deg", 24.0);
    RequireClosedRange(v.elevation_deg, "elevation_deg", -89.0, 89.0);
    v.fov_deg = r.Number("fov_deg", 30.0);
    RequireOpenRange(v.fov_deg, "fov_deg", 1.0, 170.0);
    v.projection = r.String("projection", "perspective");
    RequireOneOf(v.projection, "projection", Names{"perspective", "orthographic"});
    v.has_position = r.Has("position_mm");
    v.position_mm = r.Coordinates("position_mm", Eigen::Vector3d::Zero());
    v.target_mm = r.Coordinates("target_mm", Eigen::Vector3d(0, 0, 500));
    v.up = r.Coordinates("up", Eigen::Vector3d::UnitZ());
    if (!v.has_position && (r.Has("target_mm") || r.Has("up"))) {
      Fail(r.Has("target_mm") ? v.target_mm.loc : v.up.loc,
           "'target_mm' and 'up' place a camera with 'position_mm', which this view does not give");
    }
    if (v.has_position) {
      const Eigen::Vector3d look = v.target_mm.value - v.position_mm.value;
      if (look.norm() < 1e-6) Fail(v.target_mm.loc, "'target_mm' is where the camera is ('position_mm'): it looks nowhere");
      if (v.up.value.norm() < 1e-12) Fail(v.up.loc, "'up' must not be zero");
      if (look.normalized().cross(v.up.value.normalized()).norm() < 1e-6) {
        Fail(v.up.loc, "'up' is along the line of sight from 'position_mm' to 'target_mm'");
      }
    }
    v.feature_lines = r.Boolean("feature_lines", false);
    v.caption = r.Boolean("caption", false);
    v.scale_bar = r.Boolean("scale_bar", false);
    v.legend = r.Boolean("legend", false);
    v.orbit_deg = Angle(r, "orbit_deg", 0.0);
    v.dolly_to = DistanceScale(r, "dolly_to");
    if (v.has_position && (r.Has("orbit_deg") || r.Has("dolly_to"))) {
      Fail(r.Has("orbit_deg") ? v.orbit_deg.loc : v.dolly_to.loc,
           "'orbit_deg' and 'dolly_to' move a camera framed by azimuth and elevation; this view is "
           "placed by 'position_mm' (use [[view.keyframe]] instead)");
    }
    // what it draws: the names are checked against the parts once those are read
    v.show = r.LocatedStrings("show");
    v.hide = r.LocatedStrings("hide");
    const std::string view = "view '" + v.name.value + "': ";
    if (r.Has("show") && r.Has("hide")) {
      const SourceLoc show = r.KeyLoc("show"), hide = r.KeyLoc("hide");
      const bool hide_later = std::make_pair(hide.line, hide.column) > std::make_pair(show.line, show.column);
      Fail(hide_later ? hide : show, view + "'show' and 'hide' both given: use one ('show' draws only the parts it "
                                            "names, 'hide' all but those)");
    }
    if (r.Has("show") && v.show.empty()) Fail(r.KeyLoc("show"), view + "'show' names no part: the view would be empty");
    v.frame_at = r.LocatedNumbers("frame_at", 0.0, 1.0);
    if (r.Has("frame_at") && v.frame_at.empty()) {
      Fail(r.KeyLoc("frame_at"), view + "'frame_at' names no instant (leave it out for stowed to deployed)");
    }
    v.frame_on = r.LocatedStrings("frame_on");
    if (r.Has("frame_on") && v.frame_on.empty()) {
      Fail(r.KeyLoc("frame_on"), view + "'frame_on' names no part (leave it out for all the view draws)");
    }
    if (v.has_position && v.projection.value != "orthographic" && (r.Has("frame_at") || r.Has("frame_on"))) {
      Fail(r.KeyLoc(r.Has("frame_at") ? "frame_at" : "frame_on"),
           view + "'frame_at' and 'frame_on' frame an automatic camera; this one is placed by 'position_mm'");
    }
    v.figures_only = r.Boolean("figures_only", false);
    v.ribs = r.LocatedIntegers("ribs", 0, std::max(0, ribs - 1));
    if (r.Has("ribs") && v.ribs.empty()) Fail(r.KeyLoc("ribs"), view + "'ribs' names no rib (leave it out for all)");
    v.ribs_of = r.LocatedIntegerTable("ribs_of", 0, std::max(0, ribs - 1));
    v.every_rib = r.LocatedStrings("every_rib");
    if (r.Has("every_rib") && !r.Has("ribs")) {
      Fail(r.KeyLoc("every_rib"), view + "'every_rib' exempts names from 'ribs', which this view does not give");
    }
    const std::vector<const toml::table*> keys = r.Tables("keyframe", "[[view.keyframe]]");
    for (const toml::table* table : keys) {
      v.keyframes.push_back(ParseKeyframe(
          TableReader(path_, table, "[[view.keyframe]]", LocOf(path_, table->source()),
                      {"t_s", "at", "azimuth_deg", "elevation_deg", "distance", "position_mm", "target_mm", "up"}),
          v, t0, t1));
      const KeyframeDesc& k = v.keyframes.back();
      if (v.keyframes.size() >= 2) {
        const KeyframeDesc& before = v.keyframes[v.keyframes.size() - 2];
        if (k.t_s.value <= before.t_s.value) {
          Fail(k.t_s.loc, "keyframes out of order: t = " + FormatNumber(k.t_s.value) + " s comes after t = " +
                              FormatNumber(before.t_s.value) + " s (line " + std::to_string(before.loc.line) +
                              "); a view's keyframes must be in increasing time");
        }
        if (k.has_position != before.has_position) {
          Fail(k.loc, std::string("this keyframe is placed by ") +
                          (k.has_position ? "'position_mm'" : "azimuth, elevation and distance") +
                          ", the one at line " + std::to_string(before.loc.line) + " by " +
                          (before.has_position ? "'position_mm'" : "azimuth, elevation and distance") +
                          ": a view's keyframes use one kind");
        }
      }
    }
    if (!v.keyframes.empty()) {
      if (r.Has("orbit_deg") || r.Has("dolly_to")) {
        Fail(r.Has("orbit_deg") ? v.orbit_deg.loc : v.dolly_to.loc,
             "'orbit_deg' and 'dolly_to' and [[view.keyframe]] both move the camera: use one or the other");
      }
      if (v.has_position) {
        Fail(v.position_mm.loc, "'position_mm' places this view's camera, and so do its [[view.keyframe]]s: "
                                "use one or the other");
      }
    }
    return v;
  }

  // One [[view.keyframe]] of `view`: its time (t_s, or `at` as a share of [t0, t1]) and pose.
  KeyframeDesc ParseKeyframe(const TableReader& r, const ViewDesc& view, double t0, double t1) const {
    r.RejectUnknownKeys();
    KeyframeDesc k;
    k.loc = r.loc();
    if (r.Has("t_s") == r.Has("at")) {
      Fail(k.loc, r.Has("t_s") ? "a keyframe gives 't_s' or 'at', not both"
                               : "a keyframe needs its time: 't_s' (s) or 'at' (0 stowed .. 1 deployed)");
    }
    if (r.Has("at")) {
      const Param<double> at = r.Number("at", 0.0);
      RequireClosedRange(at, "at", 0.0, 1.0);
      k.t_s = {t0 + at.value * (t1 - t0), at.loc};
    } else {
      k.t_s = r.Number("t_s", t0);
      if (k.t_s.value < t0 - 1e-9 || k.t_s.value > t1 + 1e-9) {
        Fail(k.t_s.loc, "keyframe time t_s = " + FormatNumber(k.t_s.value) + " s is outside the animation (" +
                            FormatNumber(t0) + " to " + FormatNumber(t1) + " s)");
      }
    }
    k.has_position = r.Has("position_mm");
    k.has_angles = r.Has("azimuth_deg") || r.Has("elevation_deg") || r.Has("distance");
    if (k.has_position && k.has_angles) {
      Fail(k.loc, "a keyframe is placed by 'position_mm' or by azimuth, elevation and distance, not both");
    }
    // angles: what a keyframe leaves out is the view's
    k.azimuth_deg = Angle(r, "azimuth_deg", view.azimuth_deg.value);
    k.elevation_deg = r.Number("elevation_deg", view.elevation_deg.value);
    RequireClosedRange(k.elevation_deg, "elevation_deg", -89.0, 89.0);
    k.distance = DistanceScale(r, "distance");
    k.position_mm = r.Coordinates("position_mm", Eigen::Vector3d::Zero());
    k.target_mm = r.Coordinates("target_mm", Eigen::Vector3d(0, 0, 500));
    k.up = r.Coordinates("up", Eigen::Vector3d::UnitZ());
    if (!k.has_position && (r.Has("target_mm") || r.Has("up"))) {
      Fail(r.Has("target_mm") ? k.target_mm.loc : k.up.loc,
           "'target_mm' and 'up' place a camera with 'position_mm', which this keyframe does not give");
    }
    if (r.Has("up") && k.up.value.norm() < 1e-12) Fail(k.up.loc, "'up' must not be zero");
    if (k.has_position) {
      const Eigen::Vector3d look = k.target_mm.value - k.position_mm.value;
      if (look.norm() < 1e-6) Fail(k.target_mm.loc, "'target_mm' is where the camera is ('position_mm'): it looks nowhere");
      if (look.normalized().cross(k.up.value.normalized()).norm() < 1e-6) {
        Fail(k.up.loc, "'up' is along the line of sight from 'position_mm' to 'target_mm'");
      }
    }
    return k;
  }

  std::vector<FigureDesc> ParseFigures(const toml::table& root, const SceneDesc& scene) const {
    const Names keys = {"name", "view", "at", "title"};
    Names views;
    for (const ViewDesc& view : scene.views) views.push_back(view.name.value);
    std::vector<FigureDesc> figures;
    for (const toml::table* table : ArrayOfTables(root, "figure")) {
      TableReader r(path_, table, "[[figure]]", LocOf(path_, table->source()), keys);
      r.RejectUnknownKeys();
      FigureDesc f;
      f.loc = r.loc();
      f.name = r.RequiredString("name");
      RequireNameLength(f.name);
      const std::string& name = f.name.value;
      if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
                              std::string::npos || name[0] == '.') {
        Fail(f.name.loc, "figure name '" + name + "' must be letters, digits, '_', '-' or '.' (it names figures/<name>.png)");
      }
      for (const FigureDesc& other : figures) {
        if (other.name.value == name) Fail(f.name.loc, "figure '" + name + "' is named twice");
      }
      f.view = r.String("view", views.empty() ? std::string("iso") : std::string(views.front()));
      if (r.Has("view")) RequireOneOf(f.view, "view", views);
      f.at = r.Number("at", 1.0);
      if (!(f.at.value >= 0.0 && f.at.value <= 1.0)) {
        Fail(f.at.loc, "'at' is a deployment fraction, within [0, 1], got " + FormatNumber(f.at.value));
      }
      f.title = r.String("title", "");
      figures.push_back(std::move(f));
    }
    return figures;
  }

  // [[composite]]s and their [[composite.plot]]s. Whether a plot's columns exist is the data's
  // to say (app/composite.h checks them against the solved table), not the parser's.
  std::vector<CompositeDesc> ParseComposites(const toml::table& root, const SceneDesc& scene) const {
    const Names keys = {"name", "view", "layout", "plot_share", "title", "plot"};
    const Names plot_keys = {"x", "y", "title", "y_label"};
    Names views;
    for (const ViewDesc& view : scene.views) views.push_back(view.name.value);
    std::vector<CompositeDesc> composites;
    for (const toml::table* table : ArrayOfTables(root, "composite")) {
      TableReader r(path_, table, "[[composite]]", LocOf(path_, table->source()), keys);
      r.RejectUnknownKeys();
      CompositeDesc c;
      c.loc = r.loc();
      c.name = r.RequiredString("name");
      // composite names become file names beside the views': frames/<name>_NNNNN.png
      RequireSafeName(c.name, "file");
      for (std::string_view view : views) {
        if (view == c.name.value) {
          Fail(c.name.loc, "composite '" + c.name.value + "' has a view's name: its frames would overwrite the view's");
        }
      }
      for (const CompositeDesc& other : composites) {
        if (other.name.value == c.name.value) Fail(c.name.loc, "composite '" + c.name.value + "' is named twice");
      }
      c.view = r.String("view", views.empty() ? std::string("iso") : std::string(views.front()));
      if (r.Has("view")) RequireOneOf(c.view, "view", views);
      c.layout = r.String("layout", "right");
      RequireOneOf(c.layout, "layout", Names{"right", "below"});
      c.plot_share = r.Number("plot_share", 0.4);
      RequireClosedRange(c.plot_share, "plot_share", 0.2, 0.7);
      c.title = r.String("title", "");
      for (const toml::table* plot_table : r.Tables("plot", "[[composite.plot]]")) {
        TableReader p(path_, plot_table, "[[composite.plot]]", LocOf(path_, plot_table->source()), plot_keys);
        p.RejectUnknownKeys();
        CompositePlotDesc plot;
        plot.loc = p.loc();
        plot.x = p.String("x", "t_s");
        RequireLength(plot.x.loc, "x", plot.x.value, kMaxPatternLength, " (a column of `unfurl solve`)");
        plot.y = p.Strings("y", kMaxPatternLength, " (a column of `unfurl solve`, or a pattern with '*')");
        if (plot.y.value.empty()) {
          Fail(p.Has("y") ? plot.y.loc : plot.loc,
               "a [[composite.plot]] needs 'y', the columns it draws (as `unfurl solve` names them), e.g. y = [\"theta0_deg\"]");
        }
        plot.title = p.String("title", "");
        plot.y_label = p.String("y_label", "");
        c.plots.push_back(std::move(plot));
      }
      if (c.plots.empty()) {
        Fail(c.loc, "composite '" + c.name.value + "' has no [[composite.plot]]: give it at least one");
      }
      if (c.plots.size() > 4) {
        Fail(c.plots[4].loc, "composite '" + c.name.value + "' has " + std::to_string(c.plots.size()) +
                                 " plots; at most 4 fit beside a view");
      }
      composites.push_back(std::move(c));
    }
    return composites;
  }

  std::vector<LabelDesc> ParseLabels(const toml::table& root, const SceneDesc& scene) const {
    const Names keys = {"text", "part", "rib", "point_mm", "views"};
    std::vector<LabelDesc> labels;
    Names parts;
    for (const PartDesc& part : scene.parts) parts.push_back(part.name.value);
    if (scene.reflector.present) parts.push_back("reflector");
    Names views;
    for (const ViewDesc& view : scene.views) views.push_back(view.name.value);
    for (const toml::table* table : ArrayOfTables(root, "label")) {
      TableReader r(path_, table, "[[label]]", LocOf(path_, table->source()), keys);
      r.RejectUnknownKeys();
      LabelDesc l;
      l.loc = r.loc();
      l.text = r.RequiredString("text");
      l.part = r.String("part", "");
      if (r.Has("part")) RequireOneOf(l.part, "part", parts);
      l.rib = r.Integer("rib", 0, 0, std::max(0, scene.layout.ribs.value - 1));
      l.has_point = r.Has("point_mm");
      l.point_mm = r.Coordinates("point_mm", Eigen::Vector3d::Zero());
      if (!r.Has("part") && !l.has_point) {
        Fail(l.loc, "a label needs its anchor: 'part' (with 'point_mm' in its frame, or its centre) or "
                    "'point_mm' (a world point)");
      }
      if (l.part.value == "reflector" && !l.has_point) {
        Fail(l.part.loc, "a label on the reflector needs 'point_mm': a world point near the deployed mesh");
      }
      l.views = r.Strings("views");
      for (const std::string& name : l.views.value) RequireOneOf(Param<std::string>{name, l.views.loc}, "view", views);
      labels.push_back(std::move(l));
    }
    return labels;
  }

  std::vector<LegendEntryDesc> ParseLegend(const toml::table& root) const {
    std::vector<LegendEntryDesc> entries;
    for (const toml::table* table : ArrayOfTables(root, "legend")) {
      TableReader r(path_, table, "[[legend]]", LocOf(path_, table->source()), {"text", "color"});
      r.RejectUnknownKeys();
      LegendEntryDesc e;
      e.loc = r.loc();
      e.text = r.RequiredString("text");
      if (!r.Has("color")) Fail(e.loc, "missing required key 'color' in [[legend]]");
      e.color = r.Vector3("color", Eigen::Vector3d::Ones(), true);
      entries.push_back(std::move(e));
    }
    return entries;
  }

  std::vector<ViewDesc> ParseViews(const toml::table& root, double t0, double t1, int ribs) const {
    const Names keys = {"name",      "azimuth_deg", "elevation_deg", "fov_deg",   "projection",
                        "position_mm", "target_mm", "up",            "feature_lines", "caption",
                        "scale_bar", "legend",      "orbit_deg",     "dolly_to",  "keyframe",
                        "show",      "hide",        "ribs",          "figures_only", "frame_at",
                        "frame_on",  "every_rib",   "ribs_of"};
    std::vector<ViewDesc> views;
    for (const toml::table* table : ArrayOfTables(root, "view")) {
      views.push_back(
          ParseView(TableReader(path_, table, "[[view]]", LocOf(path_, table->source()), keys), t0, t1, ribs));
      RejectDuplicateName(views, "view");
    }
    if (views.empty()) {
      // no [[view]]: one "iso" view with the defaults, located at the file
      ViewDesc v;
      v.loc = SourceLoc{path_, 0, 0};
      v.name = {"iso", v.loc};
      v.azimuth_deg = {-60.0, v.loc};
      v.elevation_deg = {24.0, v.loc};
      v.fov_deg = {30.0, v.loc};
      v.projection = {"perspective", v.loc};
      v.feature_lines = {false, v.loc};
      v.position_mm = {Eigen::Vector3d::Zero(), v.loc};
      v.target_mm = {Eigen::Vector3d(0, 0, 500), v.loc};
      v.up = {Eigen::Vector3d::UnitZ(), v.loc};
      v.caption = {false, v.loc};
      v.scale_bar = {false, v.loc};
      v.legend = {false, v.loc};
      v.orbit_deg = {0.0, v.loc};
      v.dolly_to = {1.0, v.loc};
      v.figures_only = {false, v.loc};
      views.push_back(v);
    }
    return views;
  }

  // Every name a view's show or hide gives must be a [[part]]'s, or "reflector" / "ropes" where the
  // scene draws them: "view 'X': show: no part named 'Y' (did you mean 'Z'?)" at the name.
  void CheckViewSelections(const SceneDesc& scene) const {
    Names names;
    for (const PartDesc& part : scene.parts) names.push_back(part.name.value);
    if (scene.reflector.present) names.push_back("reflector");
    if (scene.rope.present || scene.mechanism.type.value == "torsion_spring") names.push_back("ropes");
    for (const ViewDesc& view : scene.views) {
      std::vector<Param<std::string>> named_ribs;
      for (const ViewDesc::PartRibs& entry : view.ribs_of) named_ribs.push_back(entry.name);
      const std::vector<Param<std::string>>& ribs_of = named_ribs;
      for (const auto& [key, list] : {std::make_pair("show", &view.show), std::make_pair("hide", &view.hide),
                                      std::make_pair("frame_on", &view.frame_on),
                                      std::make_pair("every_rib", &view.every_rib),
                                      std::make_pair("ribs_of", &ribs_of)}) {
        for (const Param<std::string>& name : *list) {
          if (std::find(names.begin(), names.end(), name.value) != names.end()) continue;
          const std::optional<std::string_view> near = Nearest(name.value, names);
          Fail(name.loc, "view '" + view.name.value + "': " + key + ": no part named '" + name.value + "' (" +
                             (near ? "did you mean '" + std::string(*near) + "'?" : "the scene has: " + Join(names)) +
                             ")");
        }
      }
      // ribs_of chooses among a name's instances: a part on the hub, the knit and the six-bar's
      // one rope loop have but one
      const bool release = scene.mechanism.type.value == "torsion_spring";
      for (const ViewDesc::PartRibs& entry : view.ribs_of) {
        const std::string& name = entry.name.value;
        const auto part = std::find_if(scene.parts.begin(), scene.parts.end(),
                                       [&](const PartDesc& p) { return p.name.value == name; });
        const bool once = part != scene.parts.end() ? part->body.value == "hub"
                                                    : name == "reflector" || (name == "ropes" && !release);
        if (once) {
          Fail(entry.name.loc, "view '" + view.name.value + "': ribs_of: '" + name +
                                   "' is drawn once, not on every rib: it has no instances to choose");
        }
      }
      // what the camera frames must be drawn
      auto named = [](const std::vector<Param<std::string>>& list, const std::string& name) {
        return std::any_of(list.begin(), list.end(), [&](const Param<std::string>& p) { return p.value == name; });
      };
      for (const Param<std::string>& name : view.frame_on) {
        if ((!view.show.empty() && !named(view.show, name.value)) || named(view.hide, name.value)) {
          Fail(name.loc, "view '" + view.name.value + "': frame_on: '" + name.value + "' is not drawn by this view (" +
                             (view.show.empty() ? "it is in 'hide'" : "it is not in 'show'") + ")");
        }
      }
    }
  }

  std::vector<PartDesc> ParseParts(const toml::table& root, const std::string& dir) const {
    const Names keys = {"name", "file", "node", "units", "crease_deg", "body",
                        "material", "color", "translate_mm", "rotate_deg"};
    // a file's length unit and its millimetres
    static const std::pair<std::string_view, double> kUnits[] = {
        {"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}};
    std::vector<PartDesc> parts;
    for (const toml::table* table : ArrayOfTables(root, "part")) {
      TableReader r(path_, table, "[[part]]", LocOf(path_, table->source()), keys);
      r.RejectUnknownKeys();
      PartDesc p;
      p.loc = r.loc();
      p.name = r.RequiredString("name");
      p.file = r.RequiredString("file");
      // lexically only: whether the file exists is the assets stage's business
      p.resolved_path = ResolveAgainst(dir, p.file.value);
      p.node = r.String("node", "");
      if (r.Has("node") && p.node.value.empty()) Fail(p.node.loc, "'node' must not be empty");
      p.units = r.String("units", "mm");
      Names units;
      for (const auto& [unit, mm] : kUnits) {
        units.push_back(unit);
        if (p.units.value == unit) p.mm_per_unit = mm;
      }
      RequireOneOf(p.units, "unit", units);
      p.crease_deg = r.Number("crease_deg", 30.0);
      RequireClosedRange(p.crease_deg, "crease_deg", 0.0, 180.0);
      p.body = r.RequiredString("body");
      Names bodies = ToNames(kSixBarBodyNames);
      bodies.insert(bodies.end(), kRingBodyNames.begin(), kRingBodyNames.end());
      bodies.insert(bodies.end(), kReleaseBodyNames.begin(), kReleaseBodyNames.end());
      RequireOneOf(p.body, "body", bodies);
      p.material = r.String("material", "aluminium");
      RequireOneOf(p.material, "material", ToNames(kMaterialNames));
      p.has_color = r.Has("color");
      p.color = r.Vector3("color", Eigen::Vector3d(1.0, 1.0, 1.0), true);
      p.translate_mm = r.Coordinates("translate_mm", Eigen::Vector3d::Zero());
      p.rotate_deg = r.Vector3("rotate_deg", Eigen::Vector3d::Zero(), false, kMaxAngleDeg);
      parts.push_back(std::move(p));
      RejectDuplicateName(parts, "part");
    }
    return parts;
  }

  // The last element's name must not repeat an earlier one's; the second is blamed.
  template <typename Desc>
  static void RejectDuplicateName(const std::vector<Desc>& list, std::string_view what) {
    const Desc& last = list.back();
    for (size_t i = 0; i + 1 < list.size(); ++i) {
      if (list[i].name.value == last.name.value) {
        Fail(last.name.loc, "duplicate " + std::string(what) + " name '" + last.name.value +
                                "' (first at line " + std::to_string(list[i].name.loc.line) + ")");
      }
    }
  }

  const std::string& path_;
};

}  // namespace

SceneDesc ParseScene(std::string_view text, const std::string& path) {
  if (text.size() > kMaxSceneFileBytes) {
    Fail(SourceLoc{path, 0, 0}, "scene file is larger than " + std::to_string(kMaxSceneFileBytes >> 20) +
                                    " MiB; a scene is a few kB of text (meshes are separate files)");
  }
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    Fail(LocOf(path, e.source()), std::string(e.description()));
  }
  return SceneParser(path).Parse(root);
}

SceneDesc LoadScene(const std::string& path) {
  // a device or FIFO is refused before it is opened: opening a FIFO waits for a writer, and
  // /dev/zero never ends
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) CannotOpen(path);
  if (!S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode)) {
    Fail(SourceLoc{path, 0, 0}, "cannot open scene file: not a regular file (a device, FIFO or socket)");
  }
  // fopen/fread rather than iostreams, so that errno names the cause
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) CannotOpen(path);
  std::string text;
  char buffer[1 << 16];
  size_t n = 0;
  // at most one byte past the limit: a file that grows while it is read is refused too
  while (text.size() <= kMaxSceneFileBytes && (n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    text.append(buffer, n);
  }
  if (std::ferror(file.get())) CannotOpen(path);  // e.g. a folder: EISDIR
  return ParseScene(text, path);
}

}  // namespace unfurl
