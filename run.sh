#!/usr/bin/env bash
# rastersim set-up and the two jobs of the README, on a fresh Debian 12 machine:
#   ./run.sh demo   install what is missing, build, render the snakes (an animation and one frame
#                   with a span's waveform) with RTL and model
#   ./run.sh test   install what is missing, build, run the whole test suite; then build the
#                   second attribute set (RASTERSIM_ATTRS=wide) in $BUILD-wide and run the
#                   tests that depend on it there (ctest -L attrs)
#   ./run.sh bench  install what is missing, build, print the performance figures
set -euo pipefail
cd "$(dirname "$0")"

BUILD=${BUILD:-build}
JOBS=${JOBS:-2}
PACKAGES=(build-essential cmake ninja-build ccache pkg-config verilator libglm-dev libgtest-dev
          libopenimageio-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libplplot-dev plplot-driver-cairo
          libtinyobjloader-dev)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "run.sh: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$BUILD" -j "$JOBS" "$@"
}

# The wide attribute set (rtl/attrs/wide.def): only what depends on the
# attribute table is built and run (the RTL unit benches, the frames, the
# formats, the perspective precision, lint); the host-only tests ran above.
test_wide() {
  local dir="$BUILD-wide"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_ATTRS=wide
  cmake --build "$dir" -j "$JOBS" --target attrs_tests
  ctest --test-dir "$dir" -j "$JOBS" -L attrs --output-on-failure
}

case "${1:-}" in
  demo)
    install_missing
    build --target rastersim
    mkdir -p out waves
    # The lecture's homework: the writhing snakes, a short animation through the RTL and the
    # model (every frame checked at every stream boundary), then one frame with the waveform of
    # the span at the centre of the screen.
    "$BUILD"/sim/rastersim animate --scene snakes --frames 8 --out out/snakes
    "$BUILD"/sim/rastersim render --scene snakes --engine both --out out/snakes_frame0 \
      --wave waves/snakes_span.fst --wave-span auto
    echo "the animation: out/snakes/animation.gif; the span waveform: gtkwave waves/snakes_span.gtkw"
    ;;
  test)
    install_missing
    build
    ctest --test-dir "$BUILD" -j "$JOBS" --output-on-failure
    test_wide
    ;;
  bench)
    install_missing
    build --target rastersim
    "$BUILD"/sim/rastersim bench
    ;;
  *)
    echo "usage: ./run.sh demo | test | bench" >&2
    exit 2
    ;;
esac
