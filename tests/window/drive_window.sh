#!/usr/bin/env bash
# drive_window.sh QUATVIEW MODEL OUT.png DX DY: runs the viewer in a fresh Xvfb, drags the left button from
# the window centre by (DX, DY) pixels with xdotool (DX = DY = 0: no drag), and leaves the last frame in
# OUT.png (the viewer's --screenshot-on-exit).
set -euo pipefail
if [ "${1:-}" != --inside-xvfb ]; then
  exec xvfb-run -a -s "-screen 0 1600x1000x24" bash "$0" --inside-xvfb "$@"
fi
shift
quatview=$1 model=$2 out=$3 dx=$4 dy=$5
# --exit-after is only a safety net: Esc (no drag in progress) quits once the drag is done.
"$quatview" "$model" --size 1280x800 --exit-after 60 --screenshot-on-exit "$out" &
pid=$!
wid=$(timeout 30 xdotool search --sync --onlyvisible --name '^quatview' | head -n 1)
sleep 1.5
# One binary serves both hosts, but the windowed process must not load OSMesa (it is dlopen'ed only by the
# headless commands): two GL libraries in one process is how pictures go silently black.
if grep -q libOSMesa "/proc/$pid/maps"; then
  echo "drive_window.sh: the windowed process has libOSMesa mapped" >&2
  kill "$pid"
  exit 3
fi
if [ "$dx" != 0 ] || [ "$dy" != 0 ]; then
  xdotool mousemove --window "$wid" 640 400 mousedown 1
  for i in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove --window "$wid" $((640 + dx * i / 10)) $((400 + dy * i / 10))
    sleep 0.03
  done
  sleep 0.3  # hold still before releasing, so the release starts no spin
  xdotool mouseup 1
fi
sleep 1
xdotool key --window "$wid" Escape
wait "$pid"
