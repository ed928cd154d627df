#!/usr/bin/env python3
"""Lists every `throw InputError(...)` / `throw SystemError(...)` in src/ with the literal text of
its message, and whether some file under tests/ contains a distinctive fragment of that text.

A fragment is a piece of a message literal between its format directives (%s, %.3f, ...), so a
test that checks the formatted message contains it verbatim. A site counts as tested when one of
its fragments of at least MIN_FRAGMENT characters (or its longest, when none is that long) occurs
in a test source. Sites whose message has no literal (built elsewhere and passed in) are listed as
`indirect`: their text is checked, if at all, where it is built.

  python3 tools/untested-throws.py            # the untested sites, then the counts
  python3 tools/untested-throws.py --all      # every site with its status
  python3 tools/untested-throws.py --summary  # the counts only

Run from the repository root. It exits 0 whatever it finds; it is a report, not a gate.
"""
import os
import re
import sys

MIN_FRAGMENT = 12
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
THROW = re.compile(r"\bthrow\s+(?:unfurl::)?(InputError|SystemError)\s*\(")
LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
DIRECTIVE = re.compile(r"%[-+ #0]*\d*(?:\.\d+)?[hlLzjt]*[diouxXeEfFgGaAcsp%]")


def source_files(folder, suffixes):
    for base, _, names in os.walk(os.path.join(ROOT, folder)):
        for name in sorted(names):
            if name.endswith(suffixes):
                yield os.path.join(base, name)


def strip_comments(text):
    # blank // and /* */ comments outside string literals, keeping line breaks and offsets
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif c == "'":
            j = i + 1
            while j < n and text[j] != "'":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def call_arguments(text, start):
    # the text from `start` (just past the opening parenthesis) to its matching close
    depth, i = 1, start
    while i < len(text) and depth > 0:
        c = text[i]
        if c == '"':
            i += 1
            while i < len(text) and text[i] != '"':
                i += 2 if text[i] == "\\" else 1
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        i += 1
    return text[start:i - 1]


def fragments(arguments):
    # adjacent literals ("a" "b") join; a literal's pieces between directives are fragments
    joined = re.sub(r'"\s*"', "", arguments)
    pieces = []
    for literal in LITERAL.findall(joined):
        for piece in DIRECTIVE.split(literal):
            piece = piece.strip(" :,.()'")
            if len(piece) >= 4:
                pieces.append(piece)
    return pieces


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else ""
    tests = "\n".join(open(p, encoding="utf-8", errors="replace").read()
                      for p in source_files("tests", (".cpp", ".h", ".sh", ".py", ".toml", ".txt")))
    # a test's expected text split over adjacent literals ("...has no "\n "[reflector] table") joins
    tests = re.sub(r'"\s*"', "", tests)
    rows = []
    for path in source_files("src", (".cpp", ".h")):
        text = strip_comments(open(path, encoding="utf-8", errors="replace").read())
        for match in THROW.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            pieces = fragments(call_arguments(text, match.end()))
            where = os.path.relpath(path, ROOT) + ":" + str(line)
            if not pieces:
                rows.append((where, match.group(1), "indirect", ""))
                continue
            long_ones = [p for p in pieces if len(p) >= MIN_FRAGMENT] or [max(pieces, key=len)]
            found = [p for p in long_ones if p in tests]
            shown = max(long_ones, key=len)
            rows.append((where, match.group(1), "tested" if found else "untested", found[0] if found else shown))
    for where, kind, status, fragment in rows:
        if mode == "--all" or (mode == "" and status != "tested"):
            print(f"{status:9} {kind:11} {where:45} {fragment}")
    counts = {s: sum(1 for r in rows if r[2] == s) for s in ("tested", "untested", "indirect")}
    print(f"{len(rows)} throw sites: {counts['tested']} tested, {counts['untested']} untested, "
          f"{counts['indirect']} indirect (no literal message)")


if __name__ == "__main__":
    main()
