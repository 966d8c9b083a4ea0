#!/usr/bin/env bash
# bench_compare.sh: the verilated core's draw speed, this tree against REV.
#
#   tools/bench_compare.sh [--new BIN] [--old BIN] [--scenes "S ..."] [--keep] [--jobs N] REV [RUNS]
#
# Builds REV's rastersim alone (git archive into a scratch folder under
# ${TMPDIR:-/tmp}, configured with RASTERSIM_TESTS=OFF) and this work tree's
# the same way, unless --old or --new names a binary to use instead. Then it
# runs `render --engine rtl` with both binaries in turn, RUNS times each
# (default 5), on every scene and on a file of no triangles, and prints per
# scene the median draw time, the draw cycles, the draw cycles per second
# and the ratio new/old; then the ratio of the fastest runs, which a loaded
# machine disturbs less (load only ever adds time).
#
# The measure: the draw alone. stats.json's wall_seconds covers the clear and
# the draw, and a clear costs one clock per pixel before the fast clear, one
# per 8x8 tile after it; the wall time of the empty frame (a clear, and a
# draw that ends at once) is subtracted on each side, median from median and
# least from least. Any CLI since e7085f0 writes these fields. The scratch
# folder is removed at the end unless --keep is given (then its binaries can
# be passed to --old, --new). Needs git, cmake, ninja and jq; run it on a
# quiet machine, as load only adds time.
set -euo pipefail

usage() { sed -n '4p' "$0" | sed 's/^#  *//' >&2; exit 2; }

source "$(dirname "$0")/two_sides.sh"
scenes="fill sphere fan mesh clip-stress zfight"
while [[ $# -gt 0 ]]; do
  if two_sides_option "$@"; then shift "$shift_by"; continue; fi
  case "$1" in
    --scenes) scenes=$2; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "bench_compare.sh: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[[ $# -ge 1 && $# -le 2 ]] || usage
rev=$1 runs=${2:-5}
two_sides_begin "$rev"
two_sides_build

printf 'viewport 640 480\n' > "$scratch/empty.tri"

# run SIDE CASE: one render; appends "wall cycles" to $scratch/SIDE.CASE.
run() {
  local bin=$old_bin; [[ $1 == new ]] && bin=$new_bin
  local input=(--scene "$2"); [[ $2 == empty ]] && input=(--triangles "$scratch/empty.tri")
  "$bin" render "${input[@]}" --engine rtl --quiet --out "$scratch/out-$1" > /dev/null
  jq -r '"\(.wall_seconds) \(.cycles)"' "$scratch/out-$1/stats.json" >> "$scratch/$1.$2"
}

# median FILE, fastest FILE: the median and the least of the first column.
median() { sort -g "$1" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
fastest() { sort -g "$1" | head -n 1 | awk '{ print $1 }'; }

echo "running $runs x (empty $scenes) on each side, alternately ..." >&2
for ((i = 0; i < runs; i++)); do
  for c in empty $scenes; do
    run old "$c"
    run new "$c"
  done
done

e_old=$(median "$scratch/old.empty") e_new=$(median "$scratch/new.empty")
f_old=$(fastest "$scratch/old.empty") f_new=$(fastest "$scratch/new.empty")
echo "old: $rev ($old_bin)"
echo "new: the work tree ($new_bin)"
echo "median of $runs runs each; draw = wall_seconds - that of an empty frame (old $e_old s, new $e_new s)"
printf '%-12s %10s %10s %11s %10s %10s %11s %8s %8s\n' scene "old draw s" "old cycles" "old Mcyc/s" \
  "new draw s" "new cycles" "new Mcyc/s" "new/old" "fastest"
for c in $scenes; do
  read -r oc < <(awk 'NR == 1 { print $2 }' "$scratch/old.$c")
  read -r nc < <(awk 'NR == 1 { print $2 }' "$scratch/new.$c")
  awk -v s="$c" -v ow="$(median "$scratch/old.$c")" -v nw="$(median "$scratch/new.$c")" -v oe="$e_old" \
      -v ne="$e_new" -v ofw="$(fastest "$scratch/old.$c")" -v nfw="$(fastest "$scratch/new.$c")" -v ofe="$f_old" \
      -v nfe="$f_new" -v oc="$oc" -v nc="$nc" 'BEGIN {
    od = ow - oe; nd = nw - ne; orate = oc / od; nrate = nc / nd
    fastest = (nc / (nfw - nfe)) / (oc / (ofw - ofe))
    printf "%-12s %10.4f %10d %11.3f %10.4f %10d %11.3f %8.3f %8.3f\n", s, od, oc, orate / 1e6, nd, nc, nrate / 1e6,
      nrate / orate, fastest
  }'
done
