#!/usr/bin/env bash
# drive_window.sh QUATVIEW MODEL OUTDIR SCENARIO [DX DY [ARGS...]]: runs the viewer in a fresh Xvfb, in
# OUTDIR, with XDG_CONFIG_HOME=OUTDIR/config (a fresh imgui.ini: the default panel layout, nothing kept
# from an earlier run, and the user's own settings never touched; QUATVIEW_KEEP_CONFIG=1 keeps a config
# the test prepared) whose user-dirs.dirs names OUTDIR/pictures as the pictures folder (F12 and F9 write
# to OUTDIR/pictures/quatview), with
# --record OUTDIR/record.jsonl --state-out OUTDIR/state.json --screenshot-on-exit OUTDIR/window.png and any
# further ARGS; drives it with xdotool as SCENARIO says, and quits it with Ctrl+Q. OUTDIR/exit_code holds
# the viewer's exit status, OUTDIR/stderr what it printed there; OUTDIR/notes one line per fact the scenario
# checked from outside. QUATVIEW_XVFB_SCREEN=WxH sets the screen (default 1600x1000) for larger windows,
# QUATVIEW_WINDOW_SIZE=WxH the window (default 1280x800; the panel coordinates below assume that).
#   still        open, wait, quit
#   drag         press at the centre, move by (DX, DY) in 10 steps, hold still, release
#   drag_flee    the same, then move far away right after the release (must change nothing)
#   escape       drag, then Esc twice with no drag in progress (must not quit)
#   type_euler   click the Orientation panel's Euler field, type 10, 20, 30 and Enter (xdotool's quick tap)
#   screenshots  over the view: F9 (with --record: ends nothing), O, then F12, F12 and Shift+F12, O, 0.3 s apart
#                (three new files; the overlay toggled off and on, recorded)
#   output_folder  click at (DX, DY) (the Model panel's F12/F9 folder field), type OUTDIR/chosen, Enter, F12
#   stray_typing over a panel (the left column at DX, DY) M, A, B 0.3 s apart; over the view M A B E P X as
#                fast as xdotool types (OUTDIR/held.png shows the status line then), then M alone
#   refuse_then_drag  click at (DX, DY) (a field of the Orientation panel), type 0, 0, 0, 0 and Enter
#                (refused; OUTDIR/held.png), then drag by (100, 40) over the view (OUTDIR/rest.png 1 s later)
#   snap         drag by (DX, DY), then S over the view (the snap animates to an axis-aligned orientation)
#   drag_click   drag by (100, 40), then click at (DX, DY) (a panel's button: OUTDIR/held.png before it,
#                OUTDIR/rest.png 0.3 s after)
#   click        OUTDIR/held.png, then click at (DX, DY) (e.g. a panel's title: it opens or closes), then wait
#   release      press at the centre, move by (DX, DY) in $QUATVIEW_DRAG_STEPS (default 60) equal moves
#                $QUATVIEW_DRAG_STEP_S (default 0.016) s apart, release at once without holding still;
#                OUTDIR/held.png 0.5 s after the release (the still frame is there), OUTDIR/rest.png 0.5 s
#                later (a spin: they differ)
#   keys         over the view, the keys in $QUATVIEW_KEYS (xdotool names, space-separated) 0.3 s apart
#   path         press at the centre, move along a curve to (DX, DY) at ~120 moves a second, hold still,
#                release; OUTDIR/held.png is what the X server shows 0.8 s into the hold, OUTDIR/rest.png
#                1 s after the release (the window's pixels, taken with ImageMagick's import)
set -euo pipefail
if [ "${1:-}" != --inside-xvfb ]; then
  exec xvfb-run -a -s "-screen 0 ${QUATVIEW_XVFB_SCREEN:-1600x1000}x24" bash "$0" --inside-xvfb "$@"
fi
shift
quatview=$1 model=$2 out=$3 scenario=$4 dx=${5:-0} dy=${6:-0}
shift $(($# < 6 ? $# : 6))
mkdir -p "$out"
# The viewer runs in OUTDIR: relative paths are made absolute first (the title names the model as given).
absolute() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
quatview=$(absolute "$quatview") model=$(absolute "$model") out=$(absolute "$out")
rm -f "$out"/record.jsonl "$out"/state.json "$out"/window.png "$out"/held.png "$out"/rest.png "$out"/exit_code \
  "$out"/notes "$out"/stderr "$out"/imgui.ini
rm -rf "$out"/pictures "$out"/chosen "$out"/quatview-*
if [ "${QUATVIEW_KEEP_CONFIG:-}" != 1 ]; then rm -rf "$out"/config; fi
mkdir -p "$out"/config
if [ ! -e "$out"/config/user-dirs.dirs ]; then
  printf 'XDG_PICTURES_DIR="%s/pictures"\n' "$out" > "$out"/config/user-dirs.dirs
fi
export XDG_CONFIG_HOME="$out/config"
cd "$out"
# --exit-after is only a safety net: Ctrl+Q quits once the scenario is done.
"$quatview" "$model" --size "${QUATVIEW_WINDOW_SIZE:-1280x800}" --exit-after 60 --record "$out/record.jsonl" --state-out "$out/state.json" \
  --screenshot-on-exit "$out/window.png" "$@" 2> "$out/stderr" &
pid=$!
# The title names the model once it is loaded and shown; then the panels settle over a few frames.
wid=$(timeout 30 xdotool search --sync --onlyvisible --name '^quatview - ' | head -n 1)
sleep 0.5
# One binary serves both hosts, but the windowed process must not load OSMesa (it is dlopen'ed only by the
# headless commands): two GL libraries in one process is how pictures go silently black.
if grep -q libOSMesa "/proc/$pid/maps"; then
  echo "drive_window.sh: the windowed process has libOSMesa mapped" >&2
  kill "$pid"
  exit 3
fi

drag() {
  xdotool mousemove --window "$wid" 640 400 mousedown 1
  for i in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove --window "$wid" $((640 + dx * i / 10)) $((400 + dy * i / 10))
    sleep 0.03
  done
  sleep 0.3  # hold still before releasing, so the release starts no spin
}

# One xdotool reads the whole path from a pipe: a process per move would be slower than the moves. The
# path: the straight line to (DX, DY) bowed sideways by up to 60 px, 48 moves 8 ms apart.
drag_path() {
  awk -v dx="$dx" -v dy="$dy" -v wid="$wid" 'BEGIN {
    printf "mousemove --window %s 640 400\nmousedown 1\n", wid
    len = sqrt(dx * dx + dy * dy); if (len == 0) len = 1
    for (i = 1; i <= 48; ++i) {
      t = i / 48; bow = 60 * sin(3.14159265 * t)
      x = 640 + dx * t - bow * dy / len; y = 400 + dy * t + bow * dx / len
      printf "mousemove --window %s %d %d\nsleep 0.008\n", wid, x, y
    }
  }' | xdotool -
}

# A straight drag from the centre by (DX, DY), released right after its last move: one xdotool reads the
# moves from a pipe, so the times between them are the sleeps.
drag_release() {
  awk -v dx="$dx" -v dy="$dy" -v wid="$wid" -v n="${QUATVIEW_DRAG_STEPS:-60}" -v dt="${QUATVIEW_DRAG_STEP_S:-0.016}" 'BEGIN {
    printf "mousemove --window %s 640 400\nmousedown 1\n", wid
    for (i = 1; i <= n; ++i) printf "sleep %s\nmousemove --window %s %d %d\n", dt, wid, 640 + dx * i / n, 400 + dy * i / n
    printf "mouseup 1\n"
  }' | xdotool -
}

# Click the text field at ($1, $2), replace its text by $3 and press Enter.
type_into_field() {
  xdotool mousemove --window "$wid" "$1" "$2" click 1
  sleep 0.3
  xdotool key --window "$wid" ctrl+a
  xdotool type --window "$wid" "$3"
  xdotool key --window "$wid" Return
}

screenshot() {
  import -window "$wid" "$1"
}

case "$scenario" in
  still) ;;
  drag) drag; xdotool mouseup 1 ;;
  drag_flee)
    drag
    # The release and a far move in one burst: the release must keep the last move's position.
    xdotool mouseup 1 mousemove --window "$wid" 1270 790 mousemove --window "$wid" 5 790
    ;;
  escape)
    drag; xdotool mouseup 1
    sleep 0.3
    xdotool key --window "$wid" Escape
    sleep 0.3
    xdotool key --window "$wid" Escape
    sleep 1
    if kill -0 "$pid" 2>/dev/null; then echo "alive after Esc" >> "$out/notes"; fi
    ;;
  type_euler)
    type_into_field 135 719 "10, 20, 30"
    ;;
  screenshots)
    xdotool mousemove --window "$wid" 640 400
    for key in F9 o F12 F12 shift+F12 o; do
      xdotool key --window "$wid" "$key"
      sleep 0.3
    done
    ;;
  output_folder)
    type_into_field "$dx" "$dy" "$out/chosen"
    sleep 0.3
    xdotool mousemove --window "$wid" 640 400
    sleep 0.2
    xdotool key --window "$wid" F12
    ;;
  stray_typing)
    xdotool mousemove --window "$wid" "$dx" "$dy"
    sleep 0.3
    for key in m a b; do
      xdotool key --window "$wid" "$key"
      sleep 0.3
    done
    xdotool mousemove --window "$wid" 640 400
    sleep 0.3
    xdotool type --window "$wid" mabepx
    sleep 0.5
    screenshot "$out/held.png"
    xdotool key --window "$wid" m
    ;;
  refuse_then_drag)
    type_into_field "$dx" "$dy" "0, 0, 0, 0"
    sleep 0.5
    screenshot "$out/held.png"
    # As a person does: the pointer comes to the view before the button goes down (the panels learn
    # where it is in a frame).
    xdotool mousemove --window "$wid" 640 400
    sleep 0.3
    dx=100 dy=40
    drag
    xdotool mouseup 1
    ;;
  click)
    screenshot "$out/held.png"
    xdotool mousemove --window "$wid" "$dx" "$dy" click 1
    ;;
  drag_click)
    cx=$dx cy=$dy dx=100 dy=40
    drag
    xdotool mouseup 1
    sleep 0.4
    screenshot "$out/held.png"
    xdotool mousemove --window "$wid" "$cx" "$cy" click 1
    sleep 0.3
    screenshot "$out/rest.png"
    ;;
  snap)
    drag
    xdotool mouseup 1
    sleep 0.3
    xdotool key --window "$wid" s
    ;;
  keys)
    xdotool mousemove --window "$wid" 640 400
    for key in ${QUATVIEW_KEYS:-}; do
      sleep 0.3
      xdotool key --window "$wid" "$key"
    done
    ;;
  release)
    drag_release
    sleep 0.5
    screenshot "$out/held.png"
    sleep 0.5
    screenshot "$out/rest.png"
    ;;
  path)
    drag_path
    sleep 0.8  # held still: the still frame is due 0.1 s after the last move
    screenshot "$out/held.png"
    xdotool mouseup 1
    ;;
  *) echo "drive_window.sh: unknown scenario $scenario" >&2; kill "$pid"; exit 2 ;;
esac
sleep 1
case "$scenario" in path | refuse_then_drag) screenshot "$out/rest.png" ;; esac
echo "title: $(xdotool getwindowname "$wid")" >> "$out/notes"
# The settings go to the configuration folder, never to the folder the viewer runs in.
if [ -e "$out/imgui.ini" ]; then echo "imgui.ini in the current folder" >> "$out/notes"; fi
xdotool key --window "$wid" ctrl+q
status=0
wait "$pid" || status=$?
echo "$status" > "$out/exit_code"
