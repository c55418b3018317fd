#!/usr/bin/env python3
"""Writes quatview(1) from the binary's own --help texts, so the man page never disagrees with them.

Usage: help_to_man.py QUATVIEW VERSION SUMMARY OUTPUT.1

Runs `QUATVIEW --help`, reads the command list from its "commands" block, runs `QUATVIEW COMMAND --help`
for each, and turns the texts into man(7) roff. The help texts follow one convention, which this reads:
  - the first line is "usage: quatview ..."; indented lines under it that start with "quatview" are
    further synopsis lines;
  - a line indented by two spaces is an item: its term, then two or more spaces, then its description
    (a term alone on its line takes the description from the deeper-indented lines below it);
  - a deeper-indented line continues the item above it; an unindented line is prose, and prose that ends
    with ":" heads what follows.
A help text without a "commands" block, or a command whose --help fails, fails the build.
"""
import os
import re
import subprocess
import sys


def help_text(binary, *command):
    result = subprocess.run([binary, *command, "--help"], capture_output=True, text=True)
    if result.returncode != 0 or not result.stdout.startswith("usage: "):
        sys.exit(f"help_to_man.py: `quatview {' '.join(command)} --help` exited {result.returncode} "
                 f"without a usage line: {result.stderr.strip()}")
    return result.stdout


def escape(text):
    """Plain text as roff: backslashes, hyphens (so copied options are ASCII), non-ASCII, `code` in bold."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    text = "".join(c if ord(c) < 128 else f"\\[u{ord(c):04X}]" for c in text)
    return re.sub(r"`([^`]+)`", r"\\fB\1\\fR", text)


def line(text):
    """One input line of running text; a leading '.' or "'" would be read as a request."""
    text = escape(text)
    return "\\&" + text if text[:1] in (".", "'") else text


def split_usage(text):
    """(synopsis lines, the body lines after them)."""
    lines = text.rstrip("\n").split("\n")
    synopsis = [lines[0][len("usage: "):].strip()]
    rest = lines[1:]
    while rest and rest[0][:1] == " " and rest[0].strip():
        more = rest.pop(0).strip()
        if more.startswith("quatview"):
            synopsis.append(more)
        else:
            synopsis[-1] += " " + more
    return synopsis, rest


def synopsis_roff(synopsis, command_words):
    """quatview and its command words in bold, the arguments in roman, one hanging paragraph each."""
    out = []
    for usage in synopsis:
        words = usage.split(" ")
        bold = 1 + sum(1 for w in words[1 : 1 + command_words] if re.fullmatch(r"[a-z][a-z-]*", w))
        out += [".HP", f"\\fB{escape(' '.join(words[:bold]))}\\fR {escape(' '.join(words[bold:]))}".rstrip()]
    return out


def body_roff(lines):
    """Blocks of prose and items (see the module's docstring) as .PP and .TP paragraphs."""
    out = []
    state = None  # "prose", "item" or None (after a blank line)
    item_indent = 0
    for raw in lines:
        if not raw.strip():
            state = None
            continue
        indent = len(raw) - len(raw.lstrip(" "))
        text = raw.strip()
        if indent == 0:
            if state != "prose":
                out.append(".PP")
            out.append(line(text))
            state = "prose" if not text.endswith(":") else None
            if text.endswith(":"):
                out[-1] = f"\\fB{out[-1]}\\fR"
            continue
        if state == "item" and indent > item_indent:
            out.append(line(text))  # continues the item above
            continue
        m = re.match(r"(\S(?:.*?\S)?)\s{2,}(\S.*)$", text)
        term, description = (m.group(1), m.group(2)) if m else (text, "")
        out += [".TP", f"\\fB{escape(term)}\\fR"]
        if description:
            out.append(line(description))
        state, item_indent = "item", indent
    return out


def main():
    binary, version, summary, output = sys.argv[1:5]
    top = help_text(binary)
    synopsis, body = split_usage(top)
    commands, in_commands = [], False
    for raw in body:
        if raw.startswith("commands"):
            in_commands = True
        elif in_commands and raw.strip():
            m = re.match(r"  ([a-z][a-z-]*)\s{2,}", raw)
            if not m:
                break
            commands.append(m.group(1))
        elif in_commands:
            break
    if not commands:
        sys.exit("help_to_man.py: `quatview --help` has no \"commands\" block to read the commands from")
    texts = {c: split_usage(help_text(binary, c)) for c in commands}

    roff = [f'.TH QUATVIEW 1 "" "quatview {escape(version)}" "User Commands"',
            ".\\\" Generated from the --help texts of quatview by packaging/help_to_man.py; do not edit.",
            ".nh", ".ad l",  # long option words neither hyphenated nor stretched
            ".SH NAME", f"quatview \\- {escape(summary)}", ".SH SYNOPSIS"]
    roff += synopsis_roff(synopsis, 0)
    for c in commands:
        roff += synopsis_roff(texts[c][0], 1)
    roff += [".SH DESCRIPTION"] + body_roff(body)
    roff += [".SH COMMANDS"]
    for c in commands:
        roff += [f".SS quatview {escape(c)}"] + synopsis_roff(texts[c][0], 1) + body_roff(texts[c][1])
    roff += [".SH FILES", ".TP", "\\fIPREFIX\\fB/share/quatview/quatview_plane.glb\\fR",
             "the bundled aircraft, opened when no MODEL is given; found relative to the binary "
             "(\\fIPREFIX\\fB/bin/quatview\\fR), whatever the working directory",
             ".TP", "\\fIPREFIX\\fB/share/doc/quatview/\\fR",
             "README.md and docs/, which the texts above refer to (docs/rotation.md, docs/event\\-script.md, ...)",
             ".TP", "\\fIPREFIX\\fB/include/quatview/\\fR",
             "the headers of the libraries for programs of your own: rotation.h (quatview::rotation) and trackball.h "
             "(quatview::trackball); docs/library.md describes them",
             ".TP", "\\fIPREFIX\\fB/lib/\\fR",
             "libquatview\\-rotation.a and libquatview\\-trackball.a (shared .so files in a build with "
             "BUILD_SHARED_LIBS), the CMake package cmake/quatview/ (find_package(quatview)) and the pkg\\-config "
             "files pkgconfig/quatview\\-rotation.pc and pkgconfig/quatview\\-trackball.pc"]
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    with open(output + ".tmp", "w", encoding="ascii") as f:
        f.write("\n".join(roff) + "\n")
    os.replace(output + ".tmp", output)


if __name__ == "__main__":
    main()
