#!/usr/bin/env bash
# Builds the scene parser's libFuzzer target with clang++ in OUT/build and fuzzes it for SECONDS:
# first every hostile seed once at full size, then libFuzzer from scenes/*.toml and the smaller
# hostile seeds. Exit 0: nothing found; 1: a finding (its reproducer under OUT/artifacts/) or a
# build failure; 77: no clang++ or fuzzer runtime here (exit 1 instead where CI is set).
#   bash tests/fuzz/run_scene_parser_fuzz.sh OUT [SECONDS] [libFuzzer options...]
# Env: CLANGXX (default clang++), UNFURL_FUZZ_LAUNCHER (e.g. ccache), UNFURL_FUZZ_JOBS (2).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
source_dir="$(cd "$here/../.." && pwd)"
out="${1:?usage: run_scene_parser_fuzz.sh OUT [SECONDS] [libFuzzer options...]}"
seconds="${2:-60}"
shift $(($# >= 2 ? 2 : 1))
clangxx="${CLANGXX:-clang++}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

# a missing compiler is a skip on a developer's machine, a failure in CI (as tests/tool_check.h)
missing() {
  if [ -n "${CI:-}" ] && [ "${CI}" != "0" ] && [ "${CI}" != "false" ]; then
    echo "scene_parser_fuzz: $1, and CI is set, so this test fails instead of skipping (Debian: apt-get install $2; tools/setup-debian.sh installs it)" >&2
    exit 1
  fi
  echo "scene_parser_fuzz: $1 (Debian: apt-get install $2; skipped here, a failure where CI is set)" >&2
  exit 77
}
command -v "$clangxx" >/dev/null 2>&1 || missing "$clangxx is not installed" "clang"
# the compiler alone is not enough: libFuzzer and the sanitizers' runtimes are a package of their own
probe="$out/probe"
mkdir -p "$probe"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' >"$probe/probe.cpp"
"$clangxx" -fsanitize=fuzzer,address,undefined "$probe/probe.cpp" -o "$probe/probe" 2>"$probe/probe.err" ||
  missing "$clangxx cannot link -fsanitize=fuzzer,address,undefined: $(head -c 300 "$probe/probe.err" | tr '\n' ' ')" \
          "libclang-rt-14-dev"

# the target, in its own build folder (incremental: a rerun rebuilds only what changed)
launcher=()
[ -n "${UNFURL_FUZZ_LAUNCHER:-}" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$UNFURL_FUZZ_LAUNCHER")
start=$SECONDS
if ! { cmake -S "$here" -B "$out/build" -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_BUILD_TYPE= "${launcher[@]}" &&
       cmake --build "$out/build" -j "${UNFURL_FUZZ_JOBS:-2}"; } >"$out/build.log" 2>&1; then
  cat "$out/build.log" >&2
  echo "scene_parser_fuzz: the fuzz target did not build (log: $out/build.log)" >&2
  exit 1
fi
echo "scene_parser_fuzz: built in $((SECONDS - start)) s"
fuzzer="$out/build/scene_parser_fuzz"

# hostile seeds, made here (nothing big is committed): deep nesting of every kind TOML has, huge
# arrays, long strings, many tables; big/ is replayed once at full size, small/ also seeds fuzzing
seeds="$out/seeds"
rm -rf "$seeds"
mkdir -p "$seeds/big" "$seeds/small"
repeat() { local i; for ((i = 0; i < $2; ++i)); do printf '%s' "$1"; done; }
for n in 300 5000; do
  dir=big
  [ "$n" -lt 1000 ] && dir=small
  { printf 'a = '; repeat '[' "$n"; printf '1'; repeat ']' "$n"; echo; } >"$seeds/$dir/nested_arrays_$n.toml"
  { printf 'a = '; repeat '{b = ' "$n"; printf '1'; repeat '}' "$n"; echo; } >"$seeds/$dir/nested_inline_tables_$n.toml"
  { printf '[scene'; repeat '.t' "$n"; echo ']'; echo 'x = 1'; } >"$seeds/$dir/nested_table_header_$n.toml"
  { printf 'scene'; repeat '.k' "$n"; echo ' = 1'; } >"$seeds/$dir/nested_dotted_key_$n.toml"
  for ((i = 0; i < n; ++i)); do printf '[[view]]\nname = "v%d"\n' "$i"; done >"$seeds/$dir/many_views_$n.toml"
done
{ cat "$source_dir/scenes/six_bar.toml"; echo '[[view]]'; echo 'name = "huge"';
  printf 'frame_at = ['; repeat '0.5, ' 200000; echo '1.0]'; } >"$seeds/big/huge_frame_at.toml"
{ printf 'a = ['; repeat '1, ' 200; echo '2]'; printf 'b = ['; repeat '"s", ' 200; echo '"t"]'; } >"$seeds/small/arrays.toml"
{ printf '[scene]\nname = "'; head -c 1000000 /dev/zero | tr '\0' x; echo '"'; } >"$seeds/big/long_string.toml"
{ printf '[scene]\nname = """'; head -c 3000 /dev/zero | tr '\0' '\\'; echo '"""'; } >"$seeds/small/backslashes.toml"
{ printf '[scene]\nname = "'; repeat '\u00e9\U0001F600' 300; echo '"'; } >"$seeds/small/escapes.toml"
{ printf '[scene]\n'; repeat 'x' 5000; echo ' = 1'; } >"$seeds/small/long_key.toml"
printf '[scene]\nname = "\0\xff\xfe"\n' >"$seeds/small/bad_bytes.toml"
# non-ASCII text where toml++ 3.3.0 reached __builtin_unreachable (tests/fuzz/CMakeLists.txt)
printf '[scene]\nname = "\xce\xb8\xe2\x82\x81 from 0\xc2\xb0 to 72\xc2\xb0"\n\xce\xb81 = 1\n' >"$seeds/small/non_ascii.toml"

# the corpus: the scenes (copied: libFuzzer adds what it finds to its first folder, and the source
# tree is never written) plus the small seeds; it grows from run to run in this build folder
corpus="$out/corpus"
mkdir -p "$corpus" "$out/artifacts"
cp "$source_dir"/scenes/*.toml "$seeds"/small/* "$corpus"/

# $1: what found it, $2: where its reproducer is
finding() {
  echo "scene_parser_fuzz: FINDING ($1): the reproducer is $2 (rerun it with: $fuzzer FILE)" >&2
  exit 1
}
# a finding is any crash, sanitizer report, leak, timeout (-timeout s on one input) or memory
# blow-up (-rss_limit_mb); InputError is the target's expected outcome (scene_parser_fuzz.cpp)
options=(-timeout=20 -rss_limit_mb=2560 -error_exitcode=1 -timeout_exitcode=1 -artifact_prefix="$out/artifacts/")
cd "$out"
start=$SECONDS
"$fuzzer" "${options[@]}" "$seeds"/big/* "$seeds"/small/* >"$out/replay.log" 2>&1 || { cat "$out/replay.log" >&2; finding "a hostile seed" "the last seed named above, under $seeds/"; }
echo "scene_parser_fuzz: $(ls "$seeds"/big "$seeds"/small | grep -c toml) hostile seeds replayed in $((SECONDS - start)) s"
start=$SECONDS
"$fuzzer" "${options[@]}" -max_total_time="$seconds" -print_final_stats=1 "$@" "$corpus" >"$out/fuzz.log" 2>&1 ||
  { tail -n 80 "$out/fuzz.log" >&2; finding "fuzzing" "the file named above, under $out/artifacts/"; }
{ grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^stat::new_units_added' "$out/fuzz.log" || true; } | tr '\n' ' '  # workers (-jobs) log elsewhere
echo
echo "scene_parser_fuzz: fuzzed $((SECONDS - start)) s, no finding; corpus $(ls "$corpus" | wc -l) inputs (log: $out/fuzz.log)"
