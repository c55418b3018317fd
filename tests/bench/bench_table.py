#!/usr/bin/env python3
"""The benchmark table of scripts/bench: runs quatview, the Google Benchmark binaries and (when there) f3d,
and prints one row per figure: quatview, reference, ratio, target, met?.

Usage: bench_table.py BUILD_DIR WORK_DIR DISPLAY RUNS BUNDLED_MODEL
  BUILD_DIR      holds quatview and bench/ (the benchmark binaries)
  WORK_DIR       holds the generated spheres (sphere_N.glb) and takes the scratch outputs
  DISPLAY        an X display for f3d, the window and frame_bench's GLFW host, or "" for none
  RUNS           process runs per command for the render figures (median kept)
Process timings are taken here rather than by a benchmarking tool: each ratio needs its two commands
interleaved run by run (the machine is shared), and the same runs give the peak RSS (wait4).
"""
import json, os, shutil, statistics, subprocess, sys, time

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree by the import below
import window_drag

build, work, display, runs, bundled = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
quatview = os.path.join(build, "quatview")
bench_dir = os.path.join(build, "bench")
rows = []  # (figure, quatview, reference, ratio, target, met)

def env_with(display_value=None, **extra):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    if display_value:
        env["DISPLAY"] = display_value
    env.update(extra)
    return env

def run(cmd, env, cwd=None, check=True):
    """Wall seconds and peak RSS (KiB) of one process, from fork to exit."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read().decode(errors="replace")
    proc.returncode = os.waitstatus_to_exitcode(status)
    if check and proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {err.strip()}")
    return wall, usage.ru_maxrss

def run_retried(cmd, env):
    """run(), once more when it fails (a lost display, a killed process), saying so on stderr."""
    try:
        return run(cmd, env)
    except RuntimeError as e:
        print(f"bench: {e}; running it once more", file=sys.stderr)
        return run(cmd, env)

def median_interleaved(commands, count):
    """Runs each command once to warm the caches, then `count` rounds in turn; median wall time each."""
    times = [[] for _ in commands]
    for cmd, env in commands:
        run_retried(cmd, env)
    for _ in range(count):
        for i, (cmd, env) in enumerate(commands):
            times[i].append(run_retried(cmd, env)[0])
    return [statistics.median(t) for t in times]

def gbench(name, env, *args):
    """Google Benchmark results by name, through --benchmark_out (some benchmarks print their own table)."""
    out = os.path.join(work, name + ".json")
    cmd = [os.path.join(bench_dir, name), f"--benchmark_out={out}", "--benchmark_out_format=json", *args]
    if subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode != 0:
        print(f"bench: {name} failed; running it once more", file=sys.stderr)
        subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        return {b["name"]: b for b in json.load(f)["benchmarks"]}

def ms(s): return f"{s * 1000:.0f} ms"
def add(figure, q, ref, ratio, target, met):
    rows.append((figure, q, ref, ratio, target, met))

# --- 1. quatview render vs f3d, process start -> PNG written, 1024x1024 ---
f3d = shutil.which("f3d") and display
for label, model, target in [("render 1M triangles 1024²", f"{work}/sphere_1000000.glb", 0.25),
                             ("render bundled model 1024²", bundled, 0.25),
                             ("render 10k triangles 1024²", f"{work}/sphere_10000.glb", None)]:
    q_cmd = ([quatview, "render", model, "-o", f"{work}/q.png", "--size", "1024x1024"], env_with())
    if f3d:
        f_cmd = (["f3d", model, "--output", f"{work}/f.png", "--resolution", "1024,1024", "--quiet"],
                 env_with(display))
        q, f = median_interleaved([q_cmd, f_cmd], runs)
        ratio = q / f
        add(label, ms(q), f"f3d {ms(f)}", f"{ratio:.2f}", f"≤ {target}" if target else "—",
            ("yes" if ratio <= target else "NO") if target else "—")
    else:
        (q,) = median_interleaved([q_cmd], runs)
        add(label, ms(q), "f3d not installed", "—", f"≤ {target}" if target else "—", "n/a")

# --- 2. load: time against tinygltf's bare LoadBinaryFromFile; peak RSS over the baseline ---
load = gbench("gltf_load_bench", env_with())
q_load = load["BM_QuatviewLoadModel/min_time:2.000"]["real_time"]
t_load = load["BM_TinygltfLoadBinaryFromFile/min_time:2.000"]["real_time"]
add("load 1M (parse+validate+arrays)", f"{q_load:.0f} ms", f"tinygltf {t_load:.0f} ms", f"{q_load / t_load:.2f}",
    "≤ 1.3", "yes" if q_load / t_load <= 1.3 else "NO")
big = f"{work}/sphere_1000000.glb"
# The whole `info` process (it re-executes itself once with huge pages, as a user's run does) against a
# process that only reads the file into fresh memory and copies it once, given huge pages from the start.
anchor = os.path.join(bench_dir, "read_copy_anchor")
info_s, anchor_s = median_interleaved([([quatview, "info", big, "--no-levels"], env_with()),
                                       ([anchor, big], env_with(GLIBC_TUNABLES="glibc.malloc.hugetlb=1"))], runs)
add("load 1M, whole info --no-levels process", ms(info_s), f"read + copy once {ms(anchor_s)}",
    f"{info_s / anchor_s:.2f}", "≤ 3", "yes" if info_s / anchor_s <= 3 else "NO")
base_rss = min(run([quatview, "info", "--no-levels", bundled], env_with())[1] for _ in range(3))
peak_rss = min(run([quatview, "info", "--no-levels", big], env_with())[1] for _ in range(3))
file_kib = os.path.getsize(big) / 1024
over = (peak_rss - base_rss) / file_kib
add("load 1M peak RSS over baseline", f"{(peak_rss - base_rss) / 1024:.0f} MiB",
    f"file {file_kib / 1024:.0f} MiB", f"{over:.2f}", "≤ 2.5", "yes" if over <= 2.5 else "NO")

# --- 3 and 4. frames at 1280x720: interactive (panels shown) vs a bare draw, same mesh and context ---
hosts = [("Xvfb window", env_with(display))] if display else []
hosts.append(("OSMesa", env_with(None, QUATVIEW_BENCH_HOST="osmesa")))
worst_allocs = 0.0
for host, env in hosts:
    frames = gbench("frame_bench", env)
    def frame(kind, n):
        return frames[f"{kind}/{n}/min_time:1.000/real_time"]
    for n, label in [(10000, "10k"), (100000, "100k"), (1000000, "1M")]:
        pair = frame("BM_InteractiveVsBare", n)  # bare and interactive frames alternating: same load
        ratio = pair["ratio"]
        add(f"frame {label} + panels, {host}", f"{pair['interactive_ms']:.1f} ms", f"bare {pair['bare_ms']:.1f} ms",
            f"{ratio:.2f}", "≤ 1.15", "yes" if ratio <= 1.15 else "NO")
    fps = frame("BM_InteractiveFrame", 100000)["fps"]
    add(f"fps 100k + panels, {host}", f"{fps:.0f} fps", "—", "—", "≥ 60", "yes" if fps >= 60 else "NO")
    # The still frame as the window draws it (the coarsest level under half a pixel) against the full mesh.
    still, full = (frame(kind, 1000000)["real_time"] for kind in ("BM_StillFrameMsaa4", "BM_StillFrameMsaa4FullMesh"))
    add(f"still frame 1M, 4× MSAA, {host}", f"{still:.0f} ms, level < ½ px", f"full mesh {full:.0f} ms",
        f"{still / full:.2f}", "—", "—")
    for kind in ("BM_ViewerFrame", "BM_InteractiveFrame"):
        for n in (10000, 100000, 1000000):
            worst_allocs = max(worst_allocs, frame(kind, n)["allocs_per_frame"])
add("allocations per frame (worst)", f"{worst_allocs:g}", "—", "—", "0", "yes" if worst_allocs == 0 else "NO")

# --- 4. an idle window does not redraw: CPU over 3 s once the model is up ---
if display:
    proc = subprocess.Popen([os.path.abspath(quatview), f"{work}/sphere_100000.glb", "--exit-after", "9"],
                            env=env_with(display), cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    def cpu_s():
        fields = open(f"/proc/{proc.pid}/stat").read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    time.sleep(4.0)
    c0, t0 = cpu_s(), time.perf_counter()
    time.sleep(3.0)
    idle = (cpu_s() - c0) / (time.perf_counter() - t0) * 100
    proc.wait()
    add("idle window CPU (100k model)", f"{idle:.1f} % of a core", "—", "—", "≈ 0 (≤ 2 %)", "yes" if idle <= 2 else "NO")
else:
    add("idle window CPU", "no display", "—", "—", "≈ 0", "n/a")

# --- 5. a real-window drag: xdotool at ~120 moves/s; the frames the window reports, with and without its
# interactive frames (off: every frame is the full still frame) ---
def drag_rows(label, on, off):
    """The rows of one model from the frames objects of its two drags (None: no figures, and the reason is
    on stderr already)."""
    f = window_drag.figure
    p50, p95, count = (f(on, "interactive", k) for k in ("p50_ms", "p95_ms", "count"))
    # Off, every frame is a still one: the reference is then the still frames' p50 and max.
    if f(off, "interactive", "count"):
        ref, spread = f(off, "interactive", "p50_ms"), f(off, "interactive", "p95_ms")
        ref_cell = f"off {ref:.1f} / {spread:.1f} ms" if ref is not None and spread is not None else "off n/a"
    else:
        ref, spread = f(off, "still", "p50_ms"), f(off, "still", "max_ms")
        ref_cell = f"off {ref:.1f} / max {spread:.1f} ms" if ref is not None and spread is not None else "off n/a"
    if None not in (p50, p95, count):
        add(f"drag {label}, interactive p50/p95", f"{p50:.1f} / {p95:.1f} ms, {count:.0f} frames", ref_cell,
            f"{p50 / ref:.2f}" if ref else "—", "≤ 16.7 / ≤ 25 ms", "yes" if p50 <= 16.7 and p95 <= 25 else "NO")
    else:
        if on is not None:
            print(f"bench: drag {label}: the window's frames lack interactive count, p50_ms or p95_ms", file=sys.stderr)
        add(f"drag {label}, interactive p50/p95", "n/a", ref_cell, "—", "≤ 16.7 / ≤ 25 ms", "n/a")
    worst_row(f"drag {label}, still frame after input (max)", on, off, "still_after_input_ms", 150)
    worst_row(f"drag {label}, input wait (max)", on, off, "input_wait_ms", 50)

def worst_row(figure, on, off, group, target_ms):
    """A row of a {count, p50, max} group of the frames objects: on's max (p50) against off's max."""
    f = window_drag.figure
    worst, p50, ref = f(on, group, "max"), f(on, group, "p50"), f(off, group, "max")
    ref_cell = f"off {ref:.0f} ms" if ref is not None else "off n/a"
    if f(off, group, "count") == 0:
        ref_cell = "off: none"  # e.g. a flick still spinning at exit: no motion ended in that run
    if worst is not None:
        p50_note = f" (p50 {p50:.0f})" if p50 is not None else ""
        add(figure, f"{worst:.0f} ms{p50_note}", ref_cell, "—", f"≤ {target_ms} ms", "yes" if worst <= target_ms else "NO")
    else:
        if on is not None:
            print(f"bench: {figure}: the window's frames lack {group}.max", file=sys.stderr)
        add(figure, "n/a", ref_cell, "—", f"≤ {target_ms} ms", "n/a")

def display_answers(display_value):
    """Whether the X server answers (xdpyinfo), so a lost run can be told from a lost display."""
    if not shutil.which("xdpyinfo"):
        return True
    return subprocess.run(["xdpyinfo", "-display", display_value], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL, timeout=10).returncode == 0

def drag_once_retried(label, mode, n, interactive_frames):
    """The drag's result; a lost run (no figures) is run once more and says so on stderr."""
    for attempt in (1, 2):
        run_dir = f"{work}/drag_{label}_{mode}" + ("" if attempt == 1 else "_retry")
        try:
            return window_drag.drag(quatview, f"{work}/sphere_{n}.glb", run_dir, drag_env, interactive_frames)
        except window_drag.DragFailed as e:
            answers = "the display answers" if display_answers(display) else f"the display {display} does not answer"
            again = "; running it once more" if attempt == 1 else "; no figures"
            print(f"bench: drag {label}, interactive frames {mode}: {e} ({answers}){again}", file=sys.stderr)
            if e.moves_per_s:
                move_rates.append(e.moves_per_s)
    return None

drag_env = env_with(display)
move_rates = []
drag_sizes = [(10000, "10k"), (100000, "100k"), (1000000, "1M")]
for n, label in drag_sizes:
    frames = {}
    for interactive_frames in (True, False):
        mode = "on" if interactive_frames else "off"
        if not display:
            frames[mode] = None
            continue
        result = drag_once_retried(label, mode, n, interactive_frames)
        frames[mode] = result["frames"] if result else None
        if result:
            move_rates.append(result["moves_per_s"])
            if result["spinning"]:
                print(f"bench: drag {label}, interactive frames {mode}: still spinning at exit", file=sys.stderr)
    drag_rows(label, frames["on"], frames["off"])
move_rates = [r for r in move_rates if r]
sent = f"xdotool, {window_drag.MOVES_PER_S}/s for {window_drag.DRAG_S:g} s"
if move_rates:
    add("drag moves the window got (min–max)", f"{min(move_rates):.0f}–{max(move_rates):.0f} /s", sent, "—",
        f"≈ {window_drag.MOVES_PER_S} /s", "yes" if min(move_rates) >= 0.9 * window_drag.MOVES_PER_S else "NO")
else:
    add("drag moves the window got", "no display" if not display else "n/a", sent, "—",
        f"≈ {window_drag.MOVES_PER_S} /s", "n/a")

# --- 6. trackball per event, rotation micro-benchmarks beside the lecture's (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) FLOP counts ---
tb = gbench("trackball_bench", env_with())
per_event = {k: v["real_time"] for k, v in tb.items() if k.startswith("BM_Move") or k == "BM_UpdateSpinning"}
per_event["BM_PressMoveRelease (per event)"] = tb["BM_PressMoveRelease"]["real_time"] / 3
worst = max(per_event, key=per_event.get)
add("trackball update, worst event", f"{per_event[worst]:.0f} ns", worst.replace("BM_", ""), "—", "≤ 200 ns",
    "yes" if per_event[worst] <= 200 else "NO")
rot = gbench("rotation_bench", env_with())
for name, b in rot.items():
    flops = b.get("lecture_flops")
    add(name.replace("BM_", ""), f"{b['real_time']:.1f} ns",
        f"lecture's {flops:.0f} FLOP" if flops else "lecture: —", "—", "—", "—")

# --- The table ---
header = ("figure", "quatview", "reference", "ratio", "target", "met?")
widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
line = lambda r: "| " + " | ".join(str(c).ljust(w) for c, w in zip(r, widths)) + " |"
print()
print(line(header))
print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
for r in rows:
    print(line(r))
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
print(f"\nmachine: {os.cpu_count()} cores, {cpu}; medians of {runs} interleaved runs; compare within one run only")
print('lecture\'s FLOP: the counts of G. Zachmann, "Rotationen" (Computer-Graphik I, University of Bremen); '
      "quatview rotation flops counts the code's own")
