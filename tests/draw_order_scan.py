#!/usr/bin/env python3
"""Finds two or more random draws in one full expression (DESIGN.md's determinism
rules): C++ leaves the order of function arguments and of most operands
unspecified, and gcc and clang evaluate argument lists in opposite orders, so
`Vec3(rng.normal(), rng.normal(), rng.normal())` gives the two builds different
numbers. A draw is a member call on anything named *rng* (rng.normal(),
imu_rng_->uniform(..)) or a generator handed to a function (sample(rng)).
Usage: draw_order_scan.py FILE_OR_DIR...   (exit 1 and file:line for each hit)"""
import os
import re
import sys

DRAW = re.compile(
    r"\b\w*rng\w*\s*(?:\.|->)\s*(?!save\b|load\b)\w+\s*\("      # rng.normal(  imu_rng_->uniform(
    r"|[(,]\s*&?\s*\w*rng\w*\s*(?=[),])",                      # f(rng)  f(a, rng_, b)
    re.IGNORECASE)


def strip(text):
    """Comments and string/char literals blanked, newlines kept (for line numbers)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def pieces(code):
    """Full expressions with their offsets: split at ; { } and at the sequenced
    operators && || ?: (one side of a ?: runs; && and || run left first)."""
    start = 0
    for m in re.finditer(r";|\{|\}|&&|\|\||\?|(?<!:):(?!:)", code):
        yield start, code[start:m.start()]
        start = m.end()
    yield start, code[start:]


def scan(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        code = strip(f.read())
    hits = []
    for start, expr in pieces(code):
        if len(DRAW.findall(expr)) >= 2:
            first = start + len(expr) - len(expr.lstrip())
            hits.append((code.count("\n", 0, first) + 1, " ".join(expr.split())[:160]))
    return hits


def files(args):
    for a in args:
        if os.path.isdir(a):
            for root, dirs, names in os.walk(a):
                dirs[:] = sorted(d for d in dirs if d not in ("build", "node_modules", ".git"))
                for n in sorted(names):
                    if n.endswith((".cpp", ".hpp", ".h", ".cc")):
                        yield os.path.join(root, n)
        else:
            yield a


def main():
    found = 0
    for path in files(sys.argv[1:]):
        for line, expr in scan(path):
            print(f"{path}:{line}: two or more random draws in one expression (order unspecified): {expr}")
            found += 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
