#!/usr/bin/env python3
"""GL belongs to render: no other module includes a GL header or calls a GL function, and only render
links the glad loader (PRIVATE, so its headers reach nobody else).

Allowed: src/render/ and its tests (tests/render/), examples/embed_glfw/ (a program of its own that
uses the installed trackball library, built outside this project), and Dear ImGui's OpenGL3 backend
(scripts/cmake/imgui_backend.cmake compiles it against glad, privately). platform/osmesa_context.cpp may
include <GL/osmesa.h> (which brings Mesa's <GL/gl.h> for its types) but calls nothing from it.
Usage: gl_boundary_test.py REPOSITORY_ROOT. Exit 0 when clean, 1 with one line per finding.
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tracked_files import tracked_files as list_tracked  # noqa: E402

root = os.path.realpath(sys.argv[1] if len(sys.argv) > 1 else ".")
gl_owners = ("src/render/", "tests/render/", "examples/embed_glfw/")
gl_header = re.compile(r'#\s*include\s*[<"](glad/|GL/gl\.h|GL/glext\.h|GL/glcorearb\.h|epoxy/|GLES)')
gl_call = re.compile(r"\bgl[A-Z][A-Za-z0-9]*\s*\(")
not_gl = {"glTF"}  # the file format, in prose
link_call = re.compile(r"target_link_libraries\s*\(([^)]*)\)", re.S)
glad_linkers = {"src/render/CMakeLists.txt", "scripts/cmake/imgui_backend.cmake", "tests/render/CMakeLists.txt"}


def tracked_files():
    return list_tracked(root)


def code_only(line):
    """The line without // comments and string literals (prose may name GL calls)."""
    line = re.sub(r'"(?:[^"\\]|\\.)*"', '""', line)
    return line.split("//", 1)[0]


findings = []
files = tracked_files()
for relative in files:
    path = os.path.join(root, relative)
    is_source = relative.endswith((".h", ".hpp", ".cpp", ".c", ".cc"))
    is_cmake = relative.endswith((".cmake", "CMakeLists.txt"))
    if not (is_source or is_cmake):
        continue
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError:
        continue
    if is_source and not relative.startswith(gl_owners):
        in_block_comment = False
        for number, line in enumerate(text.splitlines(), 1):
            if in_block_comment:
                if "*/" not in line:
                    continue
                line, in_block_comment = line.split("*/", 1)[1], False
            if "/*" in line and "*/" not in line.split("/*", 1)[1]:
                line, in_block_comment = line.split("/*", 1)[0], True
            if gl_header.search(line.split("//", 1)[0]):
                findings.append(f"{relative}:{number}: includes a GL header; GL is render's (src/render/)")
            for m in gl_call.finditer(code_only(line)):
                name = m.group(0).rstrip("( \t")
                if name not in not_gl:
                    findings.append(f"{relative}:{number}: calls {name}; draw through src/render/ instead")
    if is_cmake:
        for m in link_call.finditer(text):
            words = m.group(1).split()
            if "glad" not in words[1:]:
                continue
            number = text.count("\n", 0, m.start()) + 1
            if relative not in glad_linkers:
                findings.append(f"{relative}:{number}: {words[0]} links glad; only render may (privately)")
                continue
            visibility = None
            for word in words[1:]:
                if word in ("PUBLIC", "PRIVATE", "INTERFACE"):
                    visibility = word
                if word == "glad" and visibility != "PRIVATE":
                    findings.append(f"{relative}:{number}: {words[0]} links glad {visibility or 'without PRIVATE'}; "
                                    "it would hand GL to every module linking it")

for f in findings:
    print(f)
print(f"{len(findings)} use(s) of GL outside src/render in {len(files)} tracked files")
sys.exit(1 if findings else 0)
