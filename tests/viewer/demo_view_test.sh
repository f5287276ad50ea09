#!/usr/bin/env bash
# `glint demo NAME --view V` and `--stats` through the CLI: the colour view is the demo's image
# unchanged, every debug view (the counting ones and the debug-shading ones) is another image of
# the same size, an unknown view is refused without output, and --stats prints the frame's counters.
# Usage: demo_view_test.sh GLINT IMAGE_COMPARE WORKDIR
set -euo pipefail
glint=$1 compare=$2 out=$3
size=240x135
mkdir -p "$out"
rm -f "$out"/demo_*.png

"$glint" demo mirror --size $size -o "$out/demo_plain.png" >/dev/null
"$glint" demo mirror --size $size --view color -o "$out/demo_color.png" >/dev/null
"$compare" same "$out/demo_color.png" "$out/demo_plain.png"
for view in depth stencil overdraw triangles culled early-z normals uv mip; do
  "$glint" demo mirror --size $size --view $view -o "$out/demo_$view.png" >/dev/null
  "$compare" differ "$out/demo_$view.png" "$out/demo_plain.png"
done
"$compare" differ "$out/demo_overdraw.png" "$out/demo_depth.png"
"$compare" differ "$out/demo_normals.png" "$out/demo_uv.png"

if "$glint" demo mirror --size $size --view no-such-view -o "$out/demo_bad.png" 2>"$out/bad.err"; then
  echo "demo --view no-such-view should be refused"; exit 1
fi
grep -q "unknown view" "$out/bad.err"
[ ! -e "$out/demo_bad.png" ]

stats=$("$glint" demo shading --size $size --stats -o "$out/demo_stats.png")
echo "$stats" | grep -q "statistics per frame (1 frame):"
set_up=$(echo "$stats" | sed -n 's/^  triangles set up *\([0-9]*\)$/\1/p')
killed=$(echo "$stats" | sed -n 's/^  fragments killed: depth test *\([0-9]*\)$/\1/p')
[ -n "$set_up" ] && [ "$set_up" -gt 0 ] || { echo "no triangles set up in: $stats"; exit 1; }
[ -n "$killed" ] || { echo "no depth kill counter in: $stats"; exit 1; }
echo "1 passed, 0 failed"
