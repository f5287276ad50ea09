#!/usr/bin/env bash
# The live viewer under Xvfb, driven like a person would: start `glint view`, press keys and drag
# the mouse with xdotool (XTEST), take screenshots (the viewer's own read-back on key P, and the
# X server's screen with xwd), and compare them with the offline render of the same view.
# Usage: viewer_test.sh GLINT IMAGE_COMPARE WORKDIR
set -euo pipefail
glint=$1 compare=$2 out=$3
size=200x150
mkdir -p "$out"
rm -f "$out"/*.png "$out"/*.xwd

display=""
for d in $(seq 70 130); do
  if [ ! -e /tmp/.X11-unix/X$d ] && [ ! -e /tmp/.X$d-lock ]; then display=:$d; break; fi
done
[ -n "$display" ] || { echo "no free X display number"; exit 1; }
Xvfb "$display" -screen 0 320x240x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
xvfb=$!
viewer=""
cleanup() {
  [ -n "$viewer" ] && kill "$viewer" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
}
trap cleanup EXIT
export DISPLAY=$display
for _ in $(seq 200); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.05; done

"$glint" render --size $size --view depth -o "$out/offline_depth.png" >/dev/null

"$glint" view --size $size --no-hud --screenshot "$out/shot.png" >"$out/viewer.log" 2>&1 &
viewer=$!
window=$(timeout 60 xdotool search --sync --name "glint view" | head -1)
xdotool windowfocus --sync "$window" || true
sleep 0.3

# Presses P and waits for the viewer's screenshot (written atomically), then keeps it as NAME.png.
shoot() {
  rm -f "$out/shot.png"
  xdotool key p
  for _ in $(seq 600); do [ -e "$out/shot.png" ] && break; sleep 0.05; done
  [ -e "$out/shot.png" ] || { echo "no screenshot for $1"; cat "$out/viewer.log"; exit 1; }
  mv "$out/shot.png" "$out/$1.png"
  sleep 0.2  # the frame that was read back is presented after the write
}

xdotool key 2  # depth view
sleep 0.3
shoot depth
"$compare" same "$out/depth.png" "$out/offline_depth.png"
xwd -root -silent -out "$out/screen.xwd"
"$compare" screen "$out/screen.xwd" "$out/depth.png"

# Orbit: drag with the left button; the image changes.
xdotool mousemove 100 75 mousedown 1 mousemove 120 78 mousemove 150 80 mouseup 1
sleep 0.3
shoot orbit
"$compare" differ "$out/orbit.png" "$out/depth.png"

# R resets the camera: back to the offline render.
xdotool key r
sleep 0.3
shoot reset
"$compare" same "$out/reset.png" "$out/offline_depth.png"

# H shows the overlay (fps, statistics).
xdotool key h
sleep 0.3
shoot hud
"$compare" differ "$out/hud.png" "$out/offline_depth.png"

# Q quits with status 0.
quit_viewer() {
  xdotool key q
  for _ in $(seq 200); do kill -0 "$viewer" 2>/dev/null || break; sleep 0.05; done
  local status=0
  wait "$viewer" || status=$?
  viewer=""
  [ "$status" -eq 0 ] || { echo "viewer exited with $status"; cat "$out/viewer.log"; exit 1; }
}
quit_viewer

# Demos: `glint view --demo NAME` shows what `glint demo NAME --view V` renders at the window's
# size; N / B step through the demos and the scene, the view keys still apply.
"$glint" demo mirror --size $size --view overdraw -o "$out/offline_demo_overdraw.png" >/dev/null
"$glint" demo recursive-mirrors --size $size --view depth -o "$out/offline_demo_next_depth.png" >/dev/null
"$glint" view --demo mirror --view overdraw --size $size --no-hud --screenshot "$out/shot.png" >"$out/viewer.log" 2>&1 &
viewer=$!
window=$(timeout 60 xdotool search --sync --name "glint view" | head -1)
xdotool windowfocus --sync "$window" || true
sleep 0.5
shoot demo_overdraw
"$compare" same "$out/demo_overdraw.png" "$out/offline_demo_overdraw.png"
xwd -root -silent -out "$out/screen_demo.xwd"
"$compare" screen "$out/screen_demo.xwd" "$out/demo_overdraw.png"

xdotool key n  # the next demo
sleep 0.3
xdotool key 2  # depth view
sleep 0.5
shoot demo_next_depth
"$compare" same "$out/demo_next_depth.png" "$out/offline_demo_next_depth.png"

xdotool key b
sleep 0.3
xdotool key b  # back past the first demo: the scene
sleep 0.5
shoot demo_back_to_scene
"$compare" same "$out/demo_back_to_scene.png" "$out/offline_depth.png"

xdotool key n  # the first demo again, with the overlay naming it
sleep 0.3
xdotool key h
sleep 0.5
shoot demo_hud
"$compare" differ "$out/demo_hud.png" "$out/demo_next_depth.png"
quit_viewer

if "$glint" view --demo no-such-demo --size $size --frames 1 >"$out/bad_demo.log" 2>&1; then
  echo "an unknown demo should fail"; exit 1
fi
grep -q "unknown demo 'no-such-demo'" "$out/bad_demo.log"
echo "1 passed, 0 failed"
