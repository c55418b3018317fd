#!/usr/bin/env python3
"""docs/testing-your-models.md runs as written: its marked examples are taken from the page and run.

Usage: docs_example_test.py REPOSITORY_ROOT QUATVIEW_BINARY CMAKE CTEST

In a fresh folder holding a copy of the bundled model and of docs/examples/, with the binary's folder first
on PATH:
  - the "file" block is the committed file of that name, and each line of an "excerpt" block a line of it;
  - the "references" block, run with the script alone, makes the committed trace exactly and a picture
    that `quatview compare` matches with the committed one;
  - the "check" shell block exits 0 and prints the output block shown after it;
  - the "failing" shell block prints the output block shown after it (exit status 4 included);
  - the defaults the page states (thresholds, trace tolerance, most pictures) are those --help prints;
  - the "cmake" block, as the folder's CMakeLists.txt, configures and its test passes under ctest; with the
    script's half-life changed, the same test fails and leaves the trace of the failing run in the build.
The picture lines' numbers may differ with another Mesa (the comparison tolerates that); they are compared
with every number masked. Trace lines are compared exactly. Exit 0 when all hold, 1 with the differences.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True


def blocks(page):
    """{name: (kind, text)} for each fenced block after an <!-- example: NAME --> or <!-- output: NAME -->."""
    found = {}
    pattern = re.compile(r"<!-- (example|output|file|excerpt): ([a-z.-]+) -->\n```[a-z]*\n(.*?)```", re.S)
    for kind, name, text in pattern.findall(page):
        found[(kind, name)] = text
    return found


def masked(text):
    """Numbers on the picture lines ("reference 'x.png': ...") masked; everything else as it is."""
    lines = []
    for line in text.splitlines():
        lines.append(re.sub(r"\d+(\.\d+)?", "#", line) if line.startswith("reference '") else line)
    return "\n".join(lines)


def main():
    root, binary, cmake, ctest = sys.argv[1:5]
    with open(os.path.join(root, "docs", "testing-your-models.md"), encoding="utf-8") as f:
        page = f.read()
    found = blocks(page)
    problems = []
    for needed in [("file", "flick.jsonl"), ("excerpt", "flick.trace.jsonl"), ("example", "references"),
                   ("example", "check"), ("output", "check"), ("example", "failing"), ("output", "failing"),
                   ("example", "cmake")]:
        if needed not in found:
            problems.append(f"the page has no <!-- {needed[0]}: {needed[1]} --> block")
    if problems:
        print("\n".join(problems))
        return 1

    examples = os.path.join(root, "docs", "examples")
    for (kind, name), text in found.items():
        if kind not in ("file", "excerpt"):
            continue
        with open(os.path.join(examples, name), encoding="utf-8") as f:
            committed = f.read()
        if kind == "file" and text != committed:
            problems.append(f"the page's {name} is not docs/examples/{name}")
        for line in text.splitlines() if kind == "excerpt" else []:
            if line not in committed.splitlines():
                problems.append(f"docs/examples/{name} has no line {line}")

    # The defaults the page states are the ones --help prints (from the code's own constants).
    compare_help = subprocess.run([binary, "compare", "--help"], capture_output=True, text=True).stdout
    render_help = subprocess.run([binary, "render", "--help"], capture_output=True, text=True).stdout
    defaults = re.search(r"--threshold pixel=(\S+),failing=(\S+)%,mean=(\S+),max=(\S+)\.", compare_help)
    tolerance = re.search(r"--trace-tolerance-deg \(default (\S+)\)", render_help.replace("\n", " "))
    most = re.search(r"at most (\d+) pictures", render_help)
    if not (defaults and tolerance and most):
        problems.append("--help no longer states the thresholds, the trace tolerance or the most pictures")
    else:
        pixel, failing, mean, largest = defaults.groups()
        for row in [f"| `pixel` | {pixel} levels |", f"| `failing` | {failing} % |", f"| `mean` | {mean} level |",
                    f"| `max` | {largest} levels |", f"(default **{tolerance.group(1)}°**)",
                    f"At most **{most.group(1)}** pictures"]:
            if row not in page:
                problems.append(f"the page does not say {row!r}, as --help does")

    env = dict(os.environ, PATH=os.path.dirname(os.path.abspath(binary)) + os.pathsep + os.environ["PATH"])
    with tempfile.TemporaryDirectory(prefix="quatview-docs-") as folder:
        def shell(name, where=folder):
            run = subprocess.run(["sh", "-c", found[("example", name)]], cwd=where, env=env, capture_output=True,
                                 text=True, timeout=120)
            return run.returncode, run.stdout + run.stderr

        fresh = os.path.join(folder, "fresh")
        os.mkdir(fresh)
        shutil.copy(os.path.join(root, "assets", "quatview_plane.glb"), fresh)
        shutil.copy(os.path.join(examples, "flick.jsonl"), fresh)
        code, output = shell("references", fresh)
        if code != 0:
            problems.append(f"the references example exited {code}:\n{output}")
        else:
            with open(os.path.join(fresh, "flick.trace.jsonl"), encoding="utf-8") as made, \
                    open(os.path.join(examples, "flick.trace.jsonl"), encoding="utf-8") as committed:
                if made.read() != committed.read():
                    problems.append("the references example makes another trace than docs/examples/flick.trace.jsonl")
            compared = subprocess.run([binary, "compare", os.path.join(fresh, "flick.png"),
                                       os.path.join(examples, "flick.png")], capture_output=True, text=True)
            if compared.returncode != 0:
                problems.append(f"the references example's picture differs from docs/examples/flick.png:\n"
                                f"{compared.stdout}{compared.stderr}")

        shutil.copy(os.path.join(root, "assets", "quatview_plane.glb"), folder)
        for name in os.listdir(examples):
            shutil.copy(os.path.join(examples, name), folder)

        for name, expected_code in [("check", 0), ("failing", 0)]:  # the failing block ends with its echo
            code, output = shell(name)
            if code != expected_code:
                problems.append(f"the {name} example exited {code}, not {expected_code}:\n{output}")
            if masked(output) != masked(found[("output", name)]):
                problems.append(f"the {name} example printed\n{output}\ninstead of the page's\n"
                                f"{found[('output', name)]}")
        if not os.path.exists(os.path.join(folder, "flick.actual.png")):
            problems.append("the failing example wrote no flick.actual.png")

        project = os.path.join(folder, "project")
        os.mkdir(project)
        for name in ["quatview_plane.glb", "flick.jsonl", "flick.png", "flick.trace.jsonl"]:
            shutil.copy(os.path.join(folder, name), project)
        with open(os.path.join(project, "CMakeLists.txt"), "w", encoding="utf-8") as f:
            f.write(found[("example", "cmake")])
        build = os.path.join(project, "build")

        def run(command):
            return subprocess.run(command, cwd=project, env=env, capture_output=True, text=True, timeout=300)

        configured = run([cmake, "-S", project, "-B", build])
        if configured.returncode != 0:
            problems.append(f"the cmake example does not configure:\n{configured.stdout}{configured.stderr}")
        else:
            passing = run([ctest, "--test-dir", build, "--output-on-failure"])
            if passing.returncode != 0:
                problems.append(f"the cmake example's test fails:\n{passing.stdout}{passing.stderr}")
            shutil.copy(os.path.join(folder, "flick-faster-decay.jsonl"), os.path.join(project, "flick.jsonl"))
            failing = run([ctest, "--test-dir", build, "--output-on-failure"])
            if failing.returncode == 0:
                problems.append("the cmake example's test passes with the half-life changed")
            if not os.path.exists(os.path.join(build, "flick.actual.trace.jsonl")):
                problems.append("the failing cmake test left no flick.actual.trace.jsonl in the build folder")

    print("\n".join(problems) if problems else "docs/testing-your-models.md: every example runs as written")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
