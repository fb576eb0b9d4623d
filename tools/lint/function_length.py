#!/usr/bin/env python3
"""Fails when a function outside tests is longer than --max lines (issue 16, goal 6).

A function is a brace block opened at namespace or class scope after a parameter list
(or a constructor's initializer list); its length counts from the opening line to the
closing brace. Comments, strings and character literals are blanked first. Functions
still over the limit are listed, one "path<TAB>function name" per line, in --allow: each is
reported when it shrinks below the limit (so the list is kept current) and is only allowed
to stay, never to grow a new entry.

usage: tools/lint/function_length.py --max 80 --allow tools/lint/long_functions_allowed.txt DIR...
"""
import argparse
import os
import re
import sys

SOURCE = (".cpp", ".h")
OPENS_SCOPE = re.compile(r"\b(namespace|struct|class|enum|union)\b[^;()]*$")


def blank(line, in_comment):
    """The line without comments and literals; whether a /* comment is still open."""
    out, i = [], 0
    while i < len(line):
        if in_comment:
            end = line.find("*/", i)
            if end < 0:
                return "".join(out), True
            i, in_comment = end + 2, False
        elif line.startswith("//", i):
            break
        elif line.startswith("/*", i):
            in_comment, i = True, i + 2
        elif line[i] in "\"'":
            quote, i = line[i], i + 1
            while i < len(line) and line[i] != quote:
                i += 2 if line[i] == "\\" else 1
            out.append(quote * 2)
            i += 1
        else:
            out.append(line[i])
            i += 1
    return "".join(out), in_comment


def function_name(lines, start):
    """The qualified name before the parameter list of the function opened on line start."""
    head = ""
    for n in range(start, max(-1, start - 6), -1):
        head = lines[n].split("//")[0] + " " + head
        if n < start and re.search(r"[;{}]\s*$", lines[n - 1] if n > 0 else ";"):
            break
    m = re.search(r"([A-Za-z_~][\w:~]*)\s*\(", head)
    return m.group(1) if m else lines[start].strip()


def long_functions(path, limit):
    lines = open(path, encoding="utf-8", errors="replace").read().split("\n")
    stack, found, in_comment, prev = [], [], False, ""
    for n, raw in enumerate(lines):
        code, in_comment = blank(raw, in_comment)
        for k, ch in enumerate(code):
            if ch == "{":
                at_scope = all(kind == "scope" for kind, _ in stack)
                head = code[:k]
                if not at_scope:
                    kind = "block"
                elif OPENS_SCOPE.search(head) or re.match(r"\s*(namespace|extern)", code):
                    kind = "scope"
                elif re.search(r"[)>]\s*(const|noexcept|override|final|\s)*(->[^{]*)?$", head) or \
                        (not head.strip() and prev.rstrip().endswith((")", "const"))) or \
                        re.search(r"\)\s*:", head) or re.match(r"\s*:", code):
                    kind = "function"
                else:
                    kind = "block"  # an initializer or a lambda at scope level
                stack.append((kind, n))
            elif ch == "}" and stack:
                kind, start = stack.pop()
                if kind == "function" and all(s == "scope" for s, _ in stack):
                    if n - start + 1 > limit:
                        found.append((n - start + 1, function_name(lines, start)))
        if code.strip():
            prev = code
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--max", type=int, default=80)
    ap.add_argument("--allow", default="")
    ap.add_argument("dirs", nargs="+")
    a = ap.parse_args()
    allowed = set()
    if a.allow:
        for line in open(a.allow, encoding="utf-8"):
            if line.strip() and not line.startswith("#"):
                allowed.add(tuple(line.rstrip("\n").split("\t", 1)))
    seen, bad = set(), []
    for root in a.dirs:
        for dirpath, _, files in os.walk(root):
            for f in sorted(files):
                if not f.endswith(SOURCE):
                    continue
                path = os.path.join(dirpath, f)
                for length, first in long_functions(path, a.max):
                    key = (path, first)
                    seen.add(key)
                    if key not in allowed:
                        bad.append(f"{path}: {first}: {length} lines (over {a.max})")
    for path, first in sorted(allowed - seen):
        bad.append(f"{path}: '{first}' is no longer over {a.max} lines: remove it from {a.allow}")
    for b in bad:
        print(b)
    if not bad:
        print(f"ok: no function over {a.max} lines but the {len(allowed)} listed in {a.allow}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
