#!/usr/bin/env python3
"""The README's module table ("How it is built") says what the build enforces: every src/ folder with a
CMakeLists.txt has a row, every `src/<module>` row names a folder, and the modules in its "may use"
column are exactly those its target_link_libraries calls link (PUBLIC or PRIVATE). Libraries from
outside (GLM, stb, tinygltf, ...) may be named in the column but are not compared.
Usage: module_table_test.py REPOSITORY_ROOT. Exit 0 when they agree, 1 with one line per difference.
"""
import os
import re
import sys

root = os.path.realpath(sys.argv[1] if len(sys.argv) > 1 else ".")
src = os.path.join(root, "src")
modules = sorted(d for d in os.listdir(src) if os.path.isfile(os.path.join(src, d, "CMakeLists.txt")))
link_call = re.compile(r"target_link_libraries\s*\(\s*(\w+)([^)]*)\)", re.S)


def linked(module):
    """The modules `module` links, from its own CMakeLists.txt (comments dropped)."""
    with open(os.path.join(src, module, "CMakeLists.txt"), encoding="utf-8") as f:
        text = re.sub(r"#[^\n]*", "", f.read())
    names = set()
    for target, args in link_call.findall(text):
        if target == module:
            names |= {token for token in args.split() if token in modules}
    return names


def table_rows():
    """{module: set of modules in its "may use" cell} from the README's `src/<module>` rows."""
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    section = readme.split("## How it is built", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        match = re.fullmatch(r"`src/(\w+)`", cells[0]) if len(cells) >= 3 else None
        if match:
            rows[match.group(1)] = {w for w in re.split(r"[\s,;()`]+", cells[-1]) if w in modules}
    return rows


problems = []
rows = table_rows()
for module in modules:
    if module not in rows:
        problems.append(f"README: no row for src/{module}")
        continue
    links, said = linked(module), rows[module]
    if links - said:
        problems.append(f"README: src/{module} links {', '.join(sorted(links - said))}, not in its row")
    if said - links:
        problems.append(f"README: src/{module}'s row names {', '.join(sorted(said - links))}, which it does not link")
for module in sorted(set(rows) - set(modules)):
    problems.append(f"README: a row for src/{module}, which is no module folder")
print("\n".join(problems) if problems else f"module table: {len(modules)} modules agree with their CMake links")
sys.exit(1 if problems else 0)
