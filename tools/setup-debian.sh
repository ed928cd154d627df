#!/usr/bin/env bash
# Installs the Debian 12 packages unfurl needs to build, test and run, skipping apt-get entirely
# when every one is already present. Run as root (CI and fresh machines are).
set -euo pipefail

packages=(
  g++ cmake make pkg-config  # the toolchain
  libeigen3-dev              # Eigen: linear algebra in the mechanism solver
  libassimp-dev assimp-utils # assimp: CAD mesh import and export; `assimp info` to inspect parts
  libosmesa6-dev libgl-dev   # OSMesa with llvmpipe: headless OpenGL 4.5 core (--gl osmesa); GL/glcorearb.h
  libegl-dev                 # EGL headers, and libegl1: libEGL.so.1, glvnd's loader (--gl egl)
  libegl-mesa0               # libEGL_mesa.so.0: Mesa's EGL driver, surfaceless platform
  libgl1-mesa-dri            # swrast_dri.so: llvmpipe for EGL (only recommended by libegl-mesa0)
  libpng-dev                 # libpng: PNG frames and figures
  zlib1g-dev                 # zlib: the tests write the hostile zip (3MF) files the importer must refuse
  libcairo2-dev              # Cairo: plots (PNG and SVG) and the overlays on rendered frames
  fonts-dejavu-core          # DejaVu Sans: the one font plots and overlays are drawn in
  libtomlplusplus-dev        # toml++: scene files
  libgtest-dev               # GoogleTest: the test suite
  libbenchmark-dev           # Google Benchmark: build/mechanism_bench
  ffmpeg                     # ffmpeg: the MP4 and GIF videos (optional at run time: without it, frames only)
  parallel                   # GNU parallel: the test that renders shards side by side and assembles them
  python3                    # the crash and hang reproducers of tools/repro/ make their hostile inputs with it
  openimageio-tools          # idiff: the test that unfurl diff and idiff agree (tests/app/diff_idiff_test.cpp)
  clang                      # clang++: the scene parser's libFuzzer target (ctest scene_parser_fuzz, tests/fuzz/)
  libclang-rt-14-dev         # libclang_rt.fuzzer and the ASan/UBSan runtimes that target links (clang's only recommend it)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
