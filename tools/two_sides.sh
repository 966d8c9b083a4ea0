# two_sides.sh: what bench_compare.sh and same_behaviour.sh share, sourced by both:
# the options that pick the two sides, the scratch folder and the scratch builds.
#
#   source "$(dirname "$0")/two_sides.sh"
#   two_sides_option "$@"   # in the option loop: 0 and $shift_by set if it took "$1"
#   two_sides_begin REV     # the commit checked, $scratch made (removed at exit unless --keep)
#   two_sides_build         # $old_bin (REV) and $new_bin (the work tree), unless given
#
# Options: --new BIN, --old BIN (a binary to use instead of building that side),
# --keep (keep the scratch folder, and so its binaries), --jobs N (ninja's jobs).
# The builds: rastersim alone, Release, RASTERSIM_TESTS=OFF; REV from git archive.

tool=$(basename "$0")
new_bin="" old_bin="" keep=0 jobs=2 shift_by=0

two_sides_option() {
  case "$1" in
    --new) new_bin=$(realpath "$2"); shift_by=2 ;;
    --old) old_bin=$(realpath "$2"); shift_by=2 ;;
    --keep) keep=1; shift_by=1 ;;
    --jobs) jobs=$2; shift_by=2 ;;
    *) return 1 ;;
  esac
}

two_sides_begin() {
  rev=$1
  top=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
  git -C "$top" rev-parse --verify -q "$rev^{commit}" > /dev/null || { echo "$tool: no commit $rev" >&2; exit 2; }
  scratch=$(mktemp -d "${TMPDIR:-/tmp}/${tool%.sh}.XXXXXX")
  if [[ $keep == 1 ]]; then
    trap 'echo "kept: $scratch"' EXIT
  else
    trap 'rm -rf "$scratch"' EXIT
  fi
}

# two_sides_build_one SRC DIR: rastersim alone into DIR; prints the binary's path.
two_sides_build_one() {
  cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_TESTS=OFF > "$2.log" 2>&1 &&
    ninja -C "$2" -j "$jobs" rastersim >> "$2.log" 2>&1 || { tail -20 "$2.log" >&2; exit 1; }
  echo "$2/sim/rastersim"
}

two_sides_build() {
  if [[ -z $old_bin ]]; then
    echo "building $rev ..." >&2
    mkdir "$scratch/src-old"
    git -C "$top" archive "$rev" | tar -x -C "$scratch/src-old"
    old_bin=$(two_sides_build_one "$scratch/src-old" "$scratch/old")
  fi
  if [[ -z $new_bin ]]; then
    echo "building the work tree ..." >&2
    new_bin=$(two_sides_build_one "$top" "$scratch/new")
  fi
}
