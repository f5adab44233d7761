#!/usr/bin/env bash
# Regenerates media/ (the pictures and the clip the README shows) with mesosph's own commands.
#
#   scripts/media.sh RUN [FIG16_RUN...]
#
#   RUN          a finished multi-scale run (with meso/), e.g. out/main: gives
#                media/frame.png (velocity at t = 0.2 s), media/polar.png (its sigma_n polar
#                panels) and media/collapse.mp4 (960x540, the whole run)
#   FIG16_RUN    more finished runs (other aspect ratios, cell sizes) for media/fig16.png and
#                media/fig17.png, which always show RUN; directories without summary.json
#                (unfinished runs) are skipped
#
# MESOSPH (default build/release/app/mesosph) picks the executable. The run directories are
# only read: render and meso write into a scratch copy.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mesosph="${MESOSPH:-$root/build/release/app/mesosph}"
if [[ $# -lt 1 ]]; then
  sed -n '4,13p' "$0" >&2
  exit 2
fi
run="$1"
shift
for dir in "$run" "$@"; do
  [[ -d "$dir" ]] || { echo "media.sh: $dir: no such directory" >&2; exit 2; }
done

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
copy="$scratch/$(basename "$run")"
# Only what render and meso read: the frames, the scene and the meso record.
mkdir -p "$copy"
cp "$run"/particles.pvd "$run"/*.vtp "$run"/scene.json "$copy"/
cp -r "$run"/meso "$copy"/
mkdir -p "$root/media"

"$mesosph" render "$copy" --times 0.2 --size 960x540
cp "$(ls "$copy"/frames/frame_*.png | head -n 1)" "$root/media/frame.png"

"$mesosph" meso "$copy"
cp "$copy"/meso/sigma_n.png "$root/media/polar.png"

"$mesosph" render "$copy" --size 960x540 --video --fps 25
cp "$copy"/collapse.mp4 "$root/media/collapse.mp4"

finished=("$run")
for dir in "$@"; do
  [[ "$(realpath "$dir")" == "$(realpath "$run")" ]] && continue
  [[ -f "$dir/summary.json" ]] && finished+=("$dir")
done
"$mesosph" figure 16 --from "${finished[@]}" --out "$root/media/fig16.png"
"$mesosph" figure 17 --from "${finished[@]}" --out "$root/media/fig17.png"
ls -l "$root/media"
