#!/usr/bin/env bash
# readme_pictures.sh: the README's frame and waveform pictures, made again.
#
#   tools/readme_pictures.sh [--bin RASTERSIM]
#
# Renders the snakes' frame at t = 0 (640 x 480, --engine both, as `./run.sh
# demo` does) with the span at the centre of the screen traced, and writes
#   docs/img/snakes_frame0.png        the frame (the run's color.png)
#   docs/img/snakes_span_gtkwave.png  GTKWave on the generated save file of that
#                                     span, photographed on a virtual screen
# The frame is what the RTL drew (the run fails unless the RTL and the model
# agree at every stream boundary). Needs a built rastersim (default
# build/sim/rastersim) and, for the waveform, gtkwave, xvfb and imagemagick
# (Debian packages; not needed by the build or the tests). Writes nothing
# into docs/img unless both pictures were made.
set -euo pipefail

usage() { sed -n '4p' "$0" | sed 's/^#  *//' >&2; exit 2; }

top=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
bin="$top/build/sim/rastersim"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bin) bin=$(realpath "$2"); shift 2 ;;
    -h|--help) usage ;;
    *) echo "readme_pictures.sh: unknown argument $1" >&2; usage ;;
  esac
done
[[ -x "$bin" ]] || { echo "readme_pictures.sh: no rastersim at $bin (build it first)" >&2; exit 1; }
for tool in gtkwave xvfb-run import; do
  command -v "$tool" >/dev/null ||
    { echo "readme_pictures.sh: needs $tool (apt-get install gtkwave xvfb imagemagick)" >&2; exit 1; }
done

scratch=$(mktemp -d "${TMPDIR:-/tmp}/readme_pictures.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

"$bin" render --scene snakes --engine both --size 640x480 \
  --wave "$scratch/snakes_span.fst" --wave-span auto --out "$scratch/frame"

# GTKWave draws into a virtual screen of its save file's window size; the
# photograph is taken once it has loaded the trace.
cat > "$scratch/shoot.sh" <<EOF
#!/bin/sh
gtkwave "$scratch/snakes_span.gtkw" > "$scratch/gtkwave.log" 2>&1 &
sleep 8
import -window root "$scratch/wave.png"
kill \$! 2>/dev/null || true
EOF
chmod +x "$scratch/shoot.sh"
timeout 120 xvfb-run -s "-screen 0 1600x900x24" "$scratch/shoot.sh"
[[ -s "$scratch/wave.png" ]] || { echo "readme_pictures.sh: GTKWave gave no picture" >&2; exit 1; }

mkdir -p "$top/docs/img"
cp "$scratch/frame/color.png" "$top/docs/img/snakes_frame0.png"
cp "$scratch/wave.png" "$top/docs/img/snakes_span_gtkwave.png"
echo "wrote docs/img/snakes_frame0.png and docs/img/snakes_span_gtkwave.png"
