#!/usr/bin/env python3
"""Every file quatview reads is opened once, by src/fileio (regular_file.h: O_NONBLOCK, then fstat on the
descriptor), and every file it writes goes through fileio's atomic writer. So outside src/fileio no
source under src/ opens a stream (std::ifstream, std::ofstream, std::fstream, fopen) or asks
std::filesystem::is_regular_file before an open (a name swapped for a FIFO between the two hung the
render). Descriptor opens are allowed in two more places only: gltf/model_folder.cpp opens beneath the
model's folder (openat, checked with fileio's check_regular_descriptor) and cli/standard_streams.cpp
reopens a closed standard stream on /dev/null.
Usage: inputs_through_fileio_test.py REPOSITORY_ROOT. Exit 0 when clean, 1 with one line per finding.
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tracked_files import tracked_files  # noqa: E402

root = os.path.realpath(sys.argv[1] if len(sys.argv) > 1 else ".")
stream_open = re.compile(r"\bstd::(i|o)?fstream\b|\bfopen\s*\(|\bis_regular_file\s*\(")
descriptor_open = re.compile(r"::open\s*\(|\bopenat2?\s*\(")
descriptor_owners = ("src/fileio/", "src/gltf/model_folder.cpp", "src/cli/standard_streams.cpp")


def code_only(line):
    """The line without // comments and string literals (prose may name the calls)."""
    line = re.sub(r'"(?:[^"\\]|\\.)*"', '""', line)
    return line.split("//", 1)[0]


findings = []
for relative in tracked_files(root):
    if not relative.startswith("src/") or relative.startswith("src/fileio/"):
        continue
    if not relative.endswith((".h", ".cpp")):
        continue
    with open(os.path.join(root, relative), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            code = code_only(line)
            if stream_open.search(code):
                findings.append(f"{relative}:{number}: opens or checks a file without src/fileio: {line.strip()}")
            elif descriptor_open.search(code) and not relative.startswith(descriptor_owners):
                findings.append(f"{relative}:{number}: a descriptor open outside src/fileio: {line.strip()}")
for finding in findings:
    print(finding)
sys.exit(1 if findings else 0)
