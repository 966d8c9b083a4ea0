#!/usr/bin/env bash
# rastersim set-up and the jobs of the README, on a fresh Debian 12 machine:
#   ./run.sh demo   install what is missing, build, render the snakes (an animation and one frame
#                   with a span's waveform) with RTL and model
#   ./run.sh test   install what is missing, build, run the whole test suite; then build the
#                   second attribute set (RASTERSIM_ATTRS=wide) in $BUILD-wide and run the
#                   tests that depend on it there (ctest -L attrs); then the sanitizer build
#                   (RASTERSIM_SANITIZE, GCC) in $BUILD-asan, running the host, model, output,
#                   formats and CLI tests under ASan and UBSan (ctest -L sanitize); then the fuzz
#                   targets (RASTERSIM_FUZZ, clang) in $BUILD-fuzz, FUZZ_SECONDS (default 30) each
#   ./run.sh fuzz [SECONDS]
#                   install what is missing, build the fuzz targets in $BUILD-fuzz and run each
#                   for SECONDS (default 600), one after the other; what a campaign finds is kept
#                   in $BUILD-fuzz/artifacts/NAME/, the corpus it grew in $BUILD-fuzz/corpus/NAME/
#   ./run.sh bench  install what is missing, build, print the performance figures
#   ./run.sh coverage
#                   install what is missing (and lcov), build the coverage build
#                   (RASTERSIM_COVERAGE) in $BUILD-cov, run the whole test suite there (the CI
#                   fuzz seeds included), merge every model's counts and write
#                   $BUILD-cov/coverage/: index.html (genhtml), summary.md (lines, toggles,
#                   named cover points, and what is not covered with the reason from
#                   tests/coverage/uncovered.txt), annotated/ (verilator_coverage --annotate)
#   ./run.sh mutate [PATTERN ...]
#                   install what is missing, then the mutation check (tools/mutate.sh): each
#                   mutant of tests/mutants/mutants.txt (or those whose name matches a PATTERN)
#                   applied alone to a copy of the committed tree in $BUILD-mutate, its tests and
#                   fuzz seeds run; the kill ratio printed, the table in $BUILD-mutate/report.md
set -euo pipefail
cd "$(dirname "$0")"

BUILD=${BUILD:-build}
JOBS=${JOBS:-2}
PACKAGES=(build-essential cmake ninja-build ccache pkg-config verilator libglm-dev libgtest-dev
          libopenimageio-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libplplot-dev plplot-driver-cairo
          libtinyobjloader-dev clang-14 libclang-rt-14-dev llvm-14 xxd)
# The build folders share ccache entries where their compile lines agree (the
# sanitizer build's verilated core is the normal build's): paths below the
# source folder are hashed relative to it.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}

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
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_WERROR=ON
  cmake --build "$BUILD" -j "$JOBS" "$@"
}

# The wide attribute set (rtl/attrs/wide.def): only what depends on the
# attribute table is built and run (the RTL unit benches, the frames, the
# formats, the perspective precision, lint); the host-only tests ran above.
test_wide() {
  local dir="$BUILD-wide"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_ATTRS=wide -DRASTERSIM_WERROR=ON
  cmake --build "$dir" -j "$JOBS" --target attrs_tests
  ctest --test-dir "$dir" -j "$JOBS" -L attrs --output-on-failure
}

# The sanitizer build: the tests labelled "sanitize" (tests/CMakeLists.txt) built
# with ASan and UBSan; any report fails its test.
test_sanitize() {
  local dir="$BUILD-asan"
  # -DRASTERSIM_WERROR=ON as in $BUILD: the verilated core's compile lines are then
  # the normal build's, and ccache gives its objects back instead of compiling them again.
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_SANITIZE=ON -DRASTERSIM_WERROR=ON
  cmake --build "$dir" -j "$JOBS" --target sanitize_tests
  ctest --test-dir "$dir" -j "$JOBS" -L sanitize --output-on-failure
}

# The fuzz targets of tests/fuzz with libFuzzer (clang-14); their seeds and
# regression inputs replayed (ctest -L fuzz).
FUZZ_DIR="$BUILD-fuzz"
build_fuzz() {
  CXX=clang++-14 cmake -S . -B "$FUZZ_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_FUZZ=ON
  cmake --build "$FUZZ_DIR" -j "$JOBS" --target fuzz_targets
  ctest --test-dir "$FUZZ_DIR" -j "$JOBS" -L fuzz --output-on-failure
}

# fuzz_run SECONDS SEED: each target for SECONDS, one after the other, from its
# seeds and the corpus earlier runs grew; SEED 0 is a new random seed each
# run, another a fixed one (the test job's run: the same inputs each time,
# as far as the machine's speed takes it in SECONDS). A crash, a hang (an input over 10 s)
# or a leak stops the target and fails the run; the input is printed (hex) and
# kept in $FUZZ_DIR/artifacts/NAME/: add it to tests/fuzz/regressions/NAME/.
fuzz_run() {
  local seconds=$1 seed=$2 failed=()
  for name in triangle_file scene_file obj texture; do
    local corpus="$FUZZ_DIR/corpus/$name" artifacts="$FUZZ_DIR/artifacts/$name"
    mkdir -p "$corpus" "$artifacts"
    echo "run.sh: fuzzing $name for $seconds s"
    if ! "$FUZZ_DIR/tests/fuzz/fuzz_$name" -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
         -dict="tests/fuzz/$name.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
         "$corpus" "tests/fuzz/corpus/$name" > "$FUZZ_DIR/fuzz_$name.log" 2>&1; then
      tail -n 60 "$FUZZ_DIR/fuzz_$name.log"
      for f in "$artifacts"/*; do
        [ -f "$f" ] || continue
        echo "run.sh: $name found $f:"
        head -c 4096 "$f" | xxd
      done
      failed+=("$name")
    fi
    grep -E "^stat::number_of_executed_units|^Done [0-9]+ runs" "$FUZZ_DIR/fuzz_$name.log" || true
  done
  if [ ${#failed[@]} -gt 0 ]; then
    echo "run.sh: the fuzz targets ${failed[*]} found inputs that fail (above)" >&2
    return 1
  fi
}

# The coverage build and its report. The tests run as in the test job (a test that fails
# fails the job, after the report is written: what ran still counts).
coverage() {
  local dir="$BUILD-cov"
  local out="$dir/coverage"
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_COVERAGE=ON -DRASTERSIM_WERROR=ON
  cmake --build "$dir" -j "$JOBS"
  rm -rf "$out"
  mkdir -p "$out/dat"
  local status=0
  # The coverage build simulates at a fraction of the normal speed: the CI's front-end fuzz
  # campaign runs whole, outside its tests' time limit, and the 4096 x 4096 memory test (its
  # RTL is every frame test's) is left out.
  local slow='^(FuzzCampaign\.FrontEnd|CliMemory\.FullScreen4096)'
  RASTERSIM_COVERAGE_DIR="$PWD/$out/dat" ctest --test-dir "$dir" -j "$JOBS" --output-on-failure -E "$slow" ||
    status=$?
  RASTERSIM_COVERAGE_DIR="$PWD/$out/dat" "$dir/sim/rastersim" fuzz --seed 1 --streams 60 --profile front-end \
    --triangles 10000 --out "$out/fuzz-front-end" || status=$?
  verilator_coverage --write "$out/merged.dat" "$out"/dat/*.dat
  verilator_coverage --write-info "$out/merged.info" "$out/merged.dat"
  verilator_coverage --annotate "$out/annotated" "$out/merged.dat" > /dev/null
  genhtml --quiet --output-directory "$out" --title "rastersim RTL" "$out/merged.info" > /dev/null
  rm -rf "$out/dat"
  "$dir/sim/rs_coverage_summary" "$out/merged.dat" tests/coverage/uncovered.txt "$out/summary.md"
  echo "run.sh: coverage report $out/index.html, summary $out/summary.md"
  return $status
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
    test_sanitize
    build_fuzz
    fuzz_run "${FUZZ_SECONDS:-30}" 1
    ;;
  fuzz)
    install_missing
    build_fuzz
    fuzz_run "${2:-600}" 0
    ;;
  bench)
    install_missing
    build --target rastersim
    "$BUILD"/sim/rastersim bench
    ;;
  coverage)
    PACKAGES+=(lcov)
    install_missing
    coverage
    ;;
  mutate)
    install_missing
    shift
    BUILD=$BUILD JOBS=$JOBS tools/mutate.sh "$@"
    ;;
  *)
    echo "usage: ./run.sh demo | test | fuzz [SECONDS] | bench | coverage | mutate [PATTERN ...]" >&2
    exit 2
    ;;
esac
