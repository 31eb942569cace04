#!/usr/bin/env bash
# Renders the README's frames of the climbing demo (docs/readme/climb_frames.png): the headless
# demo watched from the side (game/skitter/scripts/climb_view.script), eight of its frames tiled
# by ffmpeg: on the wall's face (4.5 s), under the overhang (7.7 s), round its edge (9.7 s), on
# the slab (12 s), up the arch's south leg (29.5 s), under the lintel (35 s), down the north leg
# (40 s), on the pillar (53 s).
#   docs/readme/make_climb_frames.sh [build dir, default build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
frames=$(mktemp -d)
trap 'rm -rf "$frames"' EXIT
"$build/bin/skitter" --headless --demo --script "$root/game/skitter/scripts/climb_view.script" \
  --frames 1600 --size 320x180 --validate --out-dir "$frames"
select=""
for n in 135 231 290 360 885 1050 1200 1590; do select="$select+eq(n\\,$n)"; done
ffmpeg -loglevel error -y -start_number 0 -i "$frames/frame_%04d.png" \
  -vf "select='${select#+}',scale=240:135,tile=4x2:padding=2" -frames:v 1 \
  "$root/docs/readme/climb_frames.png"
echo "wrote $root/docs/readme/climb_frames.png"
