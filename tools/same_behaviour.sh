#!/usr/bin/env bash
# same_behaviour.sh: what rastersim makes, this tree against REV, file for file.
#
#   tools/same_behaviour.sh [--new BIN] [--old BIN] [--keep] [--jobs N] [--size WxH] REV
#
# Builds REV's rastersim alone (git archive into a scratch folder under
# ${TMPDIR:-/tmp}, RASTERSIM_TESTS=OFF) and this work tree's the same way,
# unless --old or --new names a binary to use instead. With each it renders
# every built-in scene (`rastersim scenes`) with --engine both and
# --dump-triangles, and animates the snakes and the flag for three frames;
# then it compares the two sides file for file: every image, every dumped
# stream and every stats.json byte for byte, the stats without what is
# timing (keys ending in seconds or per_second, peak_rss_bytes), the TIFF
# images without the time they were written (the DateTime tag OpenImageIO
# sets), and every log without what differs between any two runs (the
# time-left estimates and the side's output folder). It prints each file
# that differs and exits 1 if any does, 0 if all are the same.
# For a change that means to change no behaviour (a restructuring): every
# frame, stream dump and stats.json figure the same. Needs git, cmake,
# ninja, jq and perl. The scratch folder is removed at the end unless --keep.
set -euo pipefail

usage() { sed -n '4p' "$0" | sed 's/^#  *//' >&2; exit 2; }

source "$(dirname "$0")/two_sides.sh"
size=320x240
while [[ $# -gt 0 ]]; do
  if two_sides_option "$@"; then shift "$shift_by"; continue; fi
  case "$1" in
    --size) size=$2; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "same_behaviour.sh: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[[ $# -eq 1 ]] || usage
rev=$1
two_sides_begin "$rev"
two_sides_build

# make SIDE BIN: every scene's outputs into $scratch/out-SIDE/.
make_outputs() {
  local out="$scratch/out-$1" bin=$2
  mkdir -p "$out"
  "$bin" scenes | awk '{ print $1 }' > "$out/scenes.txt"
  while read -r scene; do
    echo "  $1: $scene" >&2
    "$bin" render --scene "$scene" --size "$size" --engine both --quiet --out "$out/$scene" \
      --dump-triangles "$out/$scene.tri" > "$out/$scene.log" 2>&1 || echo "exit $?" >> "$out/$scene.log"
  done < "$out/scenes.txt"
  for scene in snakes flag; do
    "$bin" animate --scene "$scene" --size "$size" --frames 3 --out "$out/animate-$scene" \
      > "$out/animate-$scene.log" 2>&1 || echo "exit $?" >> "$out/animate-$scene.log"
  done
  # stats.json without its timings.
  find "$out" -name stats.json | while read -r f; do
    jq -S 'walk(if type == "object" then with_entries(select(.key | test("(seconds|per_second|^peak_rss_bytes)$") | not)) else . end)' \
      "$f" > "$f.untimed" && mv "$f.untimed" "$f"
  done
  # The TIFF writer's DateTime tag ("YYYY:MM:DD HH:MM:SS" and its NUL) alike
  # on both sides: two runs of one binary a second apart differ there only.
  find "$out" -name '*.tif' -exec perl -0777 -pi -e 's/\d{4}:\d\d:\d\d \d\d:\d\d:\d\d\0/0000:00:00 00:00:00\0/g' {} +
  # The logs without the time left ("  2.1 s left", "  3:07 left") and with
  # the output folder named alike on both sides.
  find "$out" -name '*.log' | while read -r f; do
    sed -E -e "s#$out/#OUT/#g" -e 's/  [0-9.:]+( s)? left$//' "$f" > "$f.untimed" && mv "$f.untimed" "$f"
  done
}
make_outputs old "$old_bin"
make_outputs new "$new_bin"

status=0
(cd "$scratch/out-old" && find . -type f | sort) > "$scratch/files-old"
(cd "$scratch/out-new" && find . -type f | sort) > "$scratch/files-new"
if ! diff -u "$scratch/files-old" "$scratch/files-new" > "$scratch/files.diff"; then
  echo "different sets of files:" && cat "$scratch/files.diff"
  status=1
fi
n=0
while read -r f; do
  [[ -f "$scratch/out-new/$f" ]] || continue
  n=$((n + 1))
  if ! cmp -s "$scratch/out-old/$f" "$scratch/out-new/$f"; then
    echo "differs: $f"
    if [[ $f == *.json || $f == *.log ]]; then diff "$scratch/out-old/$f" "$scratch/out-new/$f" | head -20 || true; fi
    status=1
  fi
done < "$scratch/files-old"
if [[ $status == 0 ]]; then
  echo "same behaviour: $n files identical ($(wc -l < "$scratch/out-new/scenes.txt") scenes and 2 animations at $size, RTL and model, against $rev)"
fi
exit $status
