#!/usr/bin/env python3
"""quatview's libraries as another project uses them: `cmake --install BUILD --prefix TMP`, then the two
examples built outside the repository with only TMP to find quatview by (CMAKE_PREFIX_PATH for
examples/embed_glfw, PKG_CONFIG_PATH for examples/embed_pkgconfig), run, and their orientations compared
with what `quatview render --script` gives for the same drag.

Checks: the installed files (the public headers and nothing of src/); that the headers include only each
other, GLM and the standard library, and compile on their own; one version in `quatview --version`, the
man page, version.h, the CMake package, the pkg-config files and the linked library; both examples build
and run; each example's orientation equals the replay's (within 1e-6 rad: the same float code on both
paths, printed with 17 digits); with shared libraries, their SONAME and that they export only the public
API's qv:: symbols.

Usage: consumers_test.py BUILD_DIR SOURCE_DIR. Exit 0 when all hold, 1 with one line per failure.
"""
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

build, source = (os.path.abspath(a) for a in sys.argv[1:3])
failures = []
PUBLIC_HEADERS = {"export.h", "result.h", "rotation.h", "trackball.h", "version.h"}
STANDARD_HEADERS = {"array", "cstddef", "memory", "optional", "string", "string_view", "utility", "vector"}
TOLERANCE_RAD = 1e-6


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def run(args, cwd, env=None, timeout=300, stdin=None):
    return subprocess.run(args, cwd=cwd, env=env, input=stdin, capture_output=True, text=True, timeout=timeout)


def parse_example(output):
    """(window size, [(kind, x, y, t)], orientation time, (w, x, y, z)) from an example's output."""
    size = re.search(r"in a (\d+)x(\d+) window", output)
    events = [(k, float(x), float(y), float(t))
              for k, x, y, t in re.findall(r"^\s+(press|move|release)\s+(\S+) (\S+) at (\S+)$", output, re.M)]
    at = re.search(r"^orientation at (\S+) s: quat:(\S+)$", output, re.M)
    if not (size and events and at):
        return None
    return (int(size[1]), int(size[2])), events, float(at[1]), [float(v) for v in at[2].split(",")]


def replay(quatview, model, size, events, t_end, work, name):
    """The orientation (w, x, y, z) and spinning flag `quatview render --script` reports for the drag."""
    lines = [{"t": 0, "event": "size", "width": size[0], "height": size[1]},
             # The viewer fits the ball to the model; the library's default ball is 0.8 of half the
             # shorter side, centred: naming radius_fraction switches the fit off. The library's camera is
             # the identity (looking down -z): the viewer's straight-on angle, not its three-quarter default.
             {"t": 0, "event": "set", "radius_fraction": 0.8, "camera_angle": "straight-on"}]
    lines += [{"t": t, "event": kind, "x": x, "y": y} for kind, x, y, t in events]
    if t_end > events[-1][3]:
        lines.append({"t": t_end, "event": "frame"})
    script = os.path.join(work, name + ".jsonl")
    with open(script, "w") as f:
        f.write("".join(json.dumps(line) + "\n" for line in lines))
    state = os.path.join(work, name + "_state.json")
    rendered = run([quatview, "render", model, "--script", script, "--state-out", state,
                    "-o", os.path.join(work, name + ".png"), "--size", "64x48"], work)
    if not check(rendered.returncode == 0, f"quatview render --script {name}: {rendered.stderr.strip()}"):
        return None
    document = json.load(open(state))
    return document["orientation"]["quat_wxyz"], document["spinning"]


def angle_between(a, b):
    dot = min(1.0, abs(sum(x * y for x, y in zip(a, b))) / math.sqrt(sum(x * x for x in a) * sum(y * y for y in b)))
    return 2.0 * math.acos(dot)


def compare_with_replay(name, output, quatview, model, work):
    parsed = parse_example(output)
    if not check(parsed, f"{name}: no drag and orientation in its output:\n{output}"):
        return
    size, events, t_end, ours = parsed
    replayed = replay(quatview, model, size, events, t_end, work, name)
    if replayed:
        angle = angle_between(ours, replayed[0])
        print(f"{name}: {len(events)} events, orientation at {t_end} s {ours}; quatview render: {replayed[0]} "
              f"({angle:.3g} rad apart)")
        check(angle <= TOLERANCE_RAD, f"{name}: orientation {ours} is {angle:.3g} rad from quatview render's "
              f"{replayed[0]} for the same drag")
        check(("spinning: yes" in output) == replayed[1] or "spinning:" not in output,
              f"{name}: spinning differs from quatview render's ({replayed[1]})")


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items()
           if k not in ("DISPLAY", "WAYLAND_DISPLAY", "CMAKE_PREFIX_PATH", "PKG_CONFIG_PATH", "CPATH",
                        "LIBRARY_PATH", "CPLUS_INCLUDE_PATH")}
    env.update(extra)
    return env


with tempfile.TemporaryDirectory(prefix="quatview-consumers-") as work:
    prefix = os.path.join(work, "prefix")
    installed = run(["cmake", "--install", build, "--prefix", prefix], work)
    if installed.returncode != 0:
        print(f"cmake --install failed (build the default target first): {installed.stderr.strip()}")
        sys.exit(1)

    # --- The install tree ---
    include = os.path.join(prefix, "include")
    found = {os.path.relpath(p, include) for p in glob.glob(os.path.join(include, "**", "*"), recursive=True)
             if os.path.isfile(p)}
    check(found == {"quatview/" + h for h in PUBLIC_HEADERS}, f"include/ holds {sorted(found)}, not the public headers")
    configs = glob.glob(os.path.join(prefix, "lib*", "**", "quatviewConfig.cmake"), recursive=True)
    pcdirs = glob.glob(os.path.join(prefix, "lib*", "**", "pkgconfig", "quatview-trackball.pc"), recursive=True)
    if not (check(len(configs) == 1, f"quatviewConfig.cmake installed {len(configs)} times") and
            check(len(pcdirs) == 1, f"quatview-trackball.pc installed {len(pcdirs)} times")):
        print("\n".join(failures))
        sys.exit(1)
    cmake_dir, pkgconfig_dir = os.path.dirname(configs[0]), os.path.dirname(pcdirs[0])
    libdir = os.path.dirname(pkgconfig_dir)
    for f in ("quatviewConfigVersion.cmake", "quatviewTargets.cmake"):
        check(os.path.isfile(os.path.join(cmake_dir, f)), f"not installed: {f}")
    check(os.path.isfile(os.path.join(pkgconfig_dir, "quatview-rotation.pc")), "not installed: quatview-rotation.pc")
    libraries = {}
    for name in ("rotation", "trackball"):
        files = glob.glob(os.path.join(libdir, f"libquatview-{name}.*"))
        libraries[name] = files
        check(files, f"not installed: libquatview-{name}")

    # --- The install components cpack makes its two .debs of: quatview (program) and quatview-dev (dev) ---
    def component_files(component):
        into = os.path.join(work, "component-" + component)
        done = run(["cmake", "--install", build, "--prefix", into, "--component", component], work)
        check(done.returncode == 0, f"cmake --install --component {component}: {done.stderr.strip()}")
        return {os.path.relpath(p, into) for p in glob.glob(os.path.join(into, "**", "*"), recursive=True)
                if not os.path.isdir(p)}

    dev, program = component_files("dev"), component_files("program")
    all_files = {os.path.relpath(p, prefix) for p in glob.glob(os.path.join(prefix, "**", "*"), recursive=True)
                 if not os.path.isdir(p)}
    check(dev | program == all_files and not dev & program,
          f"the components do not split the install: only in it {sorted(all_files - dev - program)}, "
          f"in both {sorted(dev & program)}")
    check(all(f.startswith(("include/", "lib")) for f in dev), f"dev holds {sorted(dev)}")
    check(all(not f.startswith("include/") and not f.endswith((".a", ".cmake", ".pc")) for f in program),
          f"the program component holds development files: {sorted(program)}")

    # --- The public headers: only each other, GLM and the standard library; each compiles alone ---
    for header in sorted(PUBLIC_HEADERS):
        path = os.path.join(include, "quatview", header)
        for included in re.findall(r"^\s*#\s*include\s*[<\"]([^>\"]+)[>\"]", open(path).read(), re.M):
            check(included.startswith(("quatview/", "glm/")) or included in STANDARD_HEADERS,
                  f"quatview/{header} includes <{included}>, which is neither quatview's, GLM's nor the standard library's")
        alone = run(["c++", "-std=c++17", "-fsyntax-only", "-Wall", "-Wextra", "-Werror", "-I", include, "-x", "c++",
                     "-"], work, stdin=f"#include <quatview/{header}>\n")
        check(alone.returncode == 0, f"quatview/{header} does not compile on its own: {alone.stderr.strip()[:400]}")

    # --- One version everywhere ---
    quatview = os.path.join(prefix, "bin", "quatview")
    model = os.path.join(prefix, "share", "quatview", "quatview_plane.glb")
    version_line = run([quatview, "--version"], work, clean_env()).stdout.strip()
    version = version_line.removeprefix("quatview ")
    check(re.fullmatch(r"0\.\d+\.\d+", version), f"quatview --version says {version_line!r}, not quatview 0.MINOR.PATCH")
    man = open(os.path.join(prefix, "share", "man", "man1", "quatview.1")).read()
    check(f'"quatview {version}"' in man.split("\n", 1)[0], f"the man page's title line is not version {version}")
    header_version = re.search(r'QUATVIEW_VERSION_STRING "([^"]+)"', open(os.path.join(include, "quatview", "version.h")).read())
    check(header_version and header_version[1] == version, f"version.h says {header_version and header_version[1]}")
    package_version = re.search(r'set\(PACKAGE_VERSION "([^"]+)"\)',
                                open(os.path.join(cmake_dir, "quatviewConfigVersion.cmake")).read())
    check(package_version and package_version[1] == version, f"the CMake package is {package_version and package_version[1]}")
    pc_env = clean_env(PKG_CONFIG_PATH=pkgconfig_dir)
    # pkg-config gives no run path: a program linked to shared libraries in a private prefix finds them
    # through the loader's path, as its user would run it (CMake's targets carry the path themselves).
    run_env = clean_env(LD_LIBRARY_PATH=libdir)
    for name in ("rotation", "trackball"):
        modversion = run(["pkg-config", "--modversion", f"quatview-{name}"], work, pc_env).stdout.strip()
        check(modversion == version, f"pkg-config --modversion quatview-{name} says {modversion!r}, not {version}")

    # --- examples/embed_glfw with find_package(quatview), only the prefix on CMAKE_PREFIX_PATH ---
    glfw_build = os.path.join(work, "embed_glfw")
    configured = run(["cmake", "-S", os.path.join(source, "examples", "embed_glfw"), "-B", glfw_build,
                      "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={prefix}",
                      "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"], work, clean_env())
    if check(configured.returncode == 0, f"embed_glfw: cmake configure failed: {configured.stderr.strip()[-600:]}"):
        cache = open(os.path.join(glfw_build, "CMakeCache.txt")).read()
        found_dir = re.search(r"^quatview_DIR:PATH=(.*)$", cache, re.M)
        check(found_dir and os.path.realpath(found_dir[1]) == os.path.realpath(cmake_dir),
              f"embed_glfw found quatview in {found_dir and found_dir[1]}, not in the prefix")
        built = run(["cmake", "--build", glfw_build], work, clean_env())
        if check(built.returncode == 0, f"embed_glfw: build failed: {built.stdout.strip()[-800:]}"):
            ran = run([os.path.join(glfw_build, "embed_glfw"), "--headless"], work, clean_env())
            if check(ran.returncode == 0, f"embed_glfw --headless: exit {ran.returncode}: {ran.stderr.strip()}"):
                check(ran.stdout.startswith(f"quatview {version}:"),
                      f"embed_glfw links a library that is not version {version}: {ran.stdout[:40]!r}")
                print(ran.stdout, end="")
                compare_with_replay("embed_glfw", ran.stdout, quatview, model, work)

    # --- examples/embed_pkgconfig with its Makefile, only the prefix on PKG_CONFIG_PATH ---
    pc_copy = os.path.join(work, "embed_pkgconfig")
    shutil.copytree(os.path.join(source, "examples", "embed_pkgconfig"), pc_copy)
    made = run(["make", "-C", pc_copy], work, pc_env)
    if check(made.returncode == 0, f"embed_pkgconfig: make failed: {(made.stdout + made.stderr).strip()[-800:]}"):
        ran = run([os.path.join(pc_copy, "embed_pkgconfig")], work, run_env)
        if check(ran.returncode == 0, f"embed_pkgconfig: exit {ran.returncode}: {ran.stderr.strip()}"):
            print(ran.stdout, end="")
            compare_with_replay("embed_pkgconfig", ran.stdout, quatview, model, work)

    # --- docs/library.md's usage example compiles, links and does what its comments say ---
    doc = open(os.path.join(source, "docs", "library.md"), encoding="utf-8").read()
    example = re.search(r"^## A drag in 20 lines\n\n```cpp\n(.*?)^```", doc, re.S | re.M)
    if check(example, "docs/library.md has no usage example under '## A drag in 20 lines'"):
        with open(os.path.join(work, "doc_example.cpp"), "w") as f:
            f.write(example[1])
        flags = run(["pkg-config", "--cflags", "--libs", "quatview-trackball"], work, pc_env).stdout.split()
        built = run(["c++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "doc_example.cpp", "-o", "doc_example", *flags],
                    work)
        if check(built.returncode == 0, f"docs/library.md's example does not build: {built.stderr.strip()[-600:]}"):
            ran = run([os.path.join(work, "doc_example")], work, run_env)
            # Shoemake: centre to rim on the arcball is half a turn, here about the window's vertical (y).
            check(ran.returncode == 0 and "= 3.14159 rad about (0, 1, 0)" in ran.stdout,
                  f"docs/library.md's example: exit {ran.returncode}, {ran.stdout.strip()!r}, not half a turn about y")

    # --- Shared libraries: the SONAME, and only the public API exported ---
    public_api = re.compile(r"^qv::(Rotation::|VirtualTrackball::|library_version\(\)|euler_conventions(\[abi:cxx11\])?\(\)|"
                            r"rotation_about_line\(glm::vec<3, double|(slerp|nlerp|bezier|operator\*)\(qv::Rotation const&)")
    for name, files in libraries.items():
        for shared in (f for f in files if re.search(r"\.so\.\d+\.\d+$", f)):
            dynamic = run(["readelf", "-d", shared], work).stdout
            soname = re.search(r"Library soname: \[([^\]]+)\]", dynamic)
            major_minor = ".".join(version.split(".")[:2])
            check(soname and soname[1] == f"libquatview-{name}.so.{major_minor}",
                  f"{os.path.basename(shared)}: SONAME {soname and soname[1]}, not libquatview-{name}.so.{major_minor}")
            symbols = run(["nm", "-DC", "--defined-only", shared], work).stdout.splitlines()
            ours = [s.split(" ", 2)[2] for s in symbols if " qv::" in s]
            check(ours, f"{os.path.basename(shared)} exports no qv:: symbol")
            for symbol in ours:
                check(public_api.match(symbol), f"{os.path.basename(shared)} exports {symbol}, which is not public API")

for f in failures:
    print(f)
print(f"library consumers test: {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
