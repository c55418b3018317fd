"""A drag in the real window, for bench_table.py: starts `quatview MODEL` on an X display, drags the model
round with xdotool at a steady event rate, quits with Ctrl+Q and returns the "frames" object of the
window's STATE.json with the move rate the window recorded.

The drag: press the left button at the window centre, spiral out to a circle of CIRCLE_RADIUS_PX around
it and keep circling (the model keeps turning) for DRAG_S of motion at MOVES_PER_S, pausing with the
button held for each of PAUSES_S after a quarter, a half and three quarters of it (a person who stops
mid-drag and moves on), hold still for HOLD_S, release, wait AFTER_RELEASE_S, quit. One xdotool process reads its commands from a pipe (`xdotool -`) and this
script writes each move at its scheduled time: one process per event would be far too slow, and a fixed
`sleep` between chained moves would drift below the rate by the time each move takes.
"""
import json, math, os, shutil, signal, subprocess, sys, time

WINDOW_SIZE = "1280x720"
# The window builds its simplified meshes for interaction on a worker once the model is up (the title
# shows it), about 1-2 s for 1M triangles: a drag before that would measure the full mesh.
LOD_SETTLE_S = 2.5
DRAG_S = 3.0
MOVES_PER_S = 120
CIRCLE_RADIUS_PX = 150
SPIRAL_OUT_S = 0.25     # from the centre out to the circle: no jump of CIRCLE_RADIUS_PX in one event
REVOLUTION_S = 1.5      # ~630 px/s along the circle, ~5 px per move
PAUSES_S = (0.1, 0.3, 0.6)  # mid-drag, button held: shorter than, about and longer than a still frame's delay
HOLD_S = 0.5            # button still held, no motion: the motion has ended
AFTER_RELEASE_S = 1.0
TITLE_TIMEOUT_S = 30.0  # process start to the "quatview - PATH" title (the 1M model loads in well under 5 s)
EXIT_TIMEOUT_S = 10.0   # Ctrl+Q to process exit
TITLE_PREFIX = "quatview - "


class DragFailed(Exception):
    """One line: why this drag has no figures; the move rate when the drag itself ran."""

    def __init__(self, reason, moves_per_s=None):
        super().__init__(reason)
        self.moves_per_s = moves_per_s


def _xdotool(env, *args):
    """xdotool's output, or "" when it fails or hangs."""
    try:
        return subprocess.run(["xdotool", *args], env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              timeout=10, check=False).stdout.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return ""


def _first_line(path):
    try:
        with open(path, errors="replace") as f:
            return next((line.strip() for line in f if line.strip()), "")
    except OSError:
        return ""


def _wait_for_title(proc, env, err_path):
    """The window id once a window is titled "quatview - PATH" (the model is loaded); `proc` must not exit first."""
    deadline = time.monotonic() + TITLE_TIMEOUT_S
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            reason = _first_line(err_path) or "no message"
            raise DragFailed(f"the window exited ({proc.returncode}) before showing the model: {reason}")
        # By title alone: the bench's X server shows this one window (and a wrapper's pid would not match).
        ids = _xdotool(env, "search", "--name", "^" + TITLE_PREFIX).split()
        if ids:
            return ids[0]
        time.sleep(0.1)
    raise DragFailed(f"no \"{TITLE_PREFIX}PATH\" title within {TITLE_TIMEOUT_S:.0f} s")


def _window_centre(env, window):
    geometry = dict(line.split("=", 1) for line in _xdotool(env, "getwindowgeometry", "--shell", window).split()
                    if "=" in line)
    try:
        return (int(geometry["X"]) + int(geometry["WIDTH"]) // 2, int(geometry["Y"]) + int(geometry["HEIGHT"]) // 2)
    except (KeyError, ValueError):
        raise DragFailed(f"xdotool gave no geometry for window {window}") from None


def _path_point(centre, t):
    """Where the pointer is `t` seconds into the drag."""
    radius = CIRCLE_RADIUS_PX * min(1.0, t / SPIRAL_OUT_S)
    angle = 2.0 * math.pi * t / REVOLUTION_S
    return round(centre[0] + radius * math.cos(angle)), round(centre[1] + radius * math.sin(angle))


def _move_schedule():
    """(seconds after the press, seconds of motion) for each move: the pauses shift the later moves."""
    moves = round(DRAG_S * MOVES_PER_S)
    quarter = moves // (len(PAUSES_S) + 1)
    schedule, paused = [], 0.0
    for i in range(1, moves + 1):
        schedule.append((i / MOVES_PER_S + paused, i / MOVES_PER_S))
        if i % quarter == 0 and i // quarter <= len(PAUSES_S):
            paused += PAUSES_S[i // quarter - 1]
    return schedule


def _drag(env, centre):
    """Runs the drag through one xdotool process; returns the seconds of motion from the first move sent to
    the last (the pauses left out)."""
    xdo = subprocess.Popen(["xdotool", "-"], env=env, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)

    def send(command):
        xdo.stdin.write((command + "\n").encode())
        xdo.stdin.flush()

    try:
        send(f"mousemove {centre[0]} {centre[1]}")
        time.sleep(0.05)
        send("mousedown 1")
        start = time.perf_counter()
        for i, (due_s, motion_s) in enumerate(_move_schedule()):
            # Against an absolute schedule: a late wake-up is made up by the next moves, the rate holds.
            time.sleep(max(0.0, start + due_s - time.perf_counter()))
            send("mousemove {} {}".format(*_path_point(centre, motion_s)))
            if i == 0:
                first_sent = time.perf_counter()
        last_sent = time.perf_counter()
        time.sleep(HOLD_S)
        send("mouseup 1")
        time.sleep(AFTER_RELEASE_S)
        # Without --window xdotool types through XTEST into the window under the pointer (no window
        # manager: focus follows the pointer), as a real key press would.
        send("key ctrl+q")
        xdo.stdin.close()
        xdo.wait(timeout=10)
    except (BrokenPipeError, subprocess.TimeoutExpired):
        xdo.kill()
        xdo.wait()
        raise DragFailed("xdotool stopped before the drag was done") from None
    return last_sent - first_sent - sum(PAUSES_S)


def _recorded_moves(record_path):
    """The number of moves the window recorded (it records moves only while its press is down)."""
    try:
        with open(record_path) as f:
            return sum(1 for line in f if json.loads(line).get("event") == "move")
    except (OSError, ValueError, AttributeError):
        return 0


def drag(quatview, model, run_dir, env, interactive_frames=True):
    """The drag in a fresh window: {"frames": STATE.json's frames, "moves": n, "moves_per_s": r}.
    Raises DragFailed with a one-line reason; the window never outlives the call."""
    if not shutil.which("xdotool"):
        raise DragFailed("xdotool is not installed (scripts/deps --bench)")
    os.makedirs(run_dir, exist_ok=True)  # the window's cwd and settings folder: nothing of a run stays elsewhere
    state_path = os.path.join(run_dir, "state.json")
    record_path = os.path.join(run_dir, "drag.jsonl")
    err_path = os.path.join(run_dir, "stderr.txt")
    schedule_s = LOD_SETTLE_S + DRAG_S + sum(PAUSES_S) + HOLD_S + AFTER_RELEASE_S
    # --exit-after only in case Ctrl+Q does not arrive: the window still quits and writes STATE.json.
    backstop_s = TITLE_TIMEOUT_S + schedule_s + 5.0
    cmd = [os.path.abspath(quatview), os.path.abspath(model), "--size", WINDOW_SIZE, "--state-out", state_path,
           "--record", record_path, "--exit-after", f"{backstop_s:.0f}"]
    if not interactive_frames:
        cmd += ["--interactive-frames", "off"]
    try:
        with open(err_path, "wb") as err:
            # A process group of its own: a timeout ends the window and anything it started.
            proc = subprocess.Popen(cmd, env=dict(env, XDG_CONFIG_HOME=os.path.join(run_dir, "config")), cwd=run_dir,
                                    stdout=subprocess.DEVNULL, stderr=err, start_new_session=True)
    except OSError as e:
        raise DragFailed(f"could not start {quatview}: {e.strerror}") from None
    try:
        window = _wait_for_title(proc, env, err_path)
        centre = _window_centre(env, window)
        time.sleep(LOD_SETTLE_S)
        sent_span_s = _drag(env, centre)
        try:
            proc.wait(timeout=EXIT_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            print(f"bench: Ctrl+Q did not close the window; waiting for its --exit-after {backstop_s:.0f}",
                  file=sys.stderr, flush=True)
            proc.wait(timeout=backstop_s + EXIT_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise DragFailed("the window did not quit (killed)") from None
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    if proc.returncode != 0:
        raise DragFailed(f"the window exited with {proc.returncode}: {_first_line(err_path) or 'no message'}")
    try:
        with open(state_path) as f:
            state = json.load(f)
    except OSError:
        raise DragFailed("the window wrote no STATE.json") from None
    except ValueError as e:
        raise DragFailed(f"STATE.json is not JSON ({e})") from None
    # The rate the window got: every move it recorded over the time they took to send. (The recorded
    # times are when the window handled each move, bunched behind slow frames.)
    moves = _recorded_moves(record_path)
    rate = (moves - 1) / sent_span_s if moves > 1 and sent_span_s > 0 else None
    if moves == 0:
        raise DragFailed("the window recorded no drag (did the press at the centre land on a panel?)")
    frames = state.get("frames") if isinstance(state, dict) else None
    if not isinstance(frames, dict):
        raise DragFailed("STATE.json has no \"frames\" (this quatview does not report its frames)", rate)
    return {"frames": frames, "moves": moves, "moves_per_s": rate, "spinning": state.get("spinning") is True}


def figure(frames, *keys):
    """A number in the frames object (e.g. figure(frames, "interactive", "p95_ms")), or None when the window
    did not report it."""
    value = frames
    for key in keys:
        value = value.get(key) if isinstance(value, dict) else None
    is_number = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    return float(value) if is_number else None
