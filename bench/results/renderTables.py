#!/usr/bin/env python3
"""Rewrite the markdown tables of the documentation from their CSV files.

usage: python3 bench/results/renderTables.py [--check] [PAGE.md ...]   (default: every .md under docs/)

A table in a page is the text between two markers:

    <!-- table: heaveSloshing/closure.csv -->
    | ... the table, rewritten by this script ... |
    <!-- end table -->

The path is relative to the page's folder. The CSV's first row is the header; every cell is copied
as it stands (no rounding, no reformatting), so a number in a page is the number in its CSV.
`<!-- table: hydrostatic/end.csv columns: model | H/dx | steps -->` shows only those columns, in
that order (a study script may write more columns than a page shows).
The study scripts (bench/validation/analyse.py, bench/sloshing/summarise.py --csv,
bench/stability/analyse.py --csv) write those CSVs. With --check nothing is written, and the exit
status is 1 if a page is out of date or a CSV is missing; --check also fails when a PNG under docs/
is referenced by no page, or a page references an image that does not exist. Debian's python3,
standard library only.
"""
import csv
import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BLOCK = re.compile(r"(<!-- table: *(?P<path>[^ ]+?)(?: +columns: *(?P<cols>.*?))? *-->\n)(?P<body>.*?)"
                   r"(<!-- end table -->)", re.S)


def markdown(path, cols=None):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    if not rows:
        raise ValueError("%s: empty" % path)
    if cols:
        missing = [c for c in cols if c not in rows[0]]
        if missing:
            raise ValueError("%s: no column %s" % (path, ", ".join(repr(c) for c in missing)))
        index = [rows[0].index(c) for c in cols]
        rows = [[r[i] if i < len(r) else "" for i in index] if len(r) == len(rows[0]) else r for r in rows]
    width = len(rows[0])
    out = ["| " + " | ".join(rows[0]) + " |", "|" + "|".join(" --- " for _ in rows[0]) + "|"]
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != width:
            raise ValueError("%s line %d: %d cells, the header has %d" % (path, n, len(r), width))
        out.append("| " + " | ".join(c.replace("|", "\\|") for c in r) + " |")
    return "\n".join(out) + "\n"


def render(page):
    text = open(page).read()
    problems = []

    def one(m):
        csv_path = os.path.join(os.path.dirname(page), m.group("path"))
        try:
            cols = [c.strip() for c in m.group("cols").split("|")] if m.group("cols") else None
            return m.group(1) + markdown(csv_path, cols) + m.group(5)
        except (OSError, ValueError) as e:
            problems.append("%s: %s" % (os.path.relpath(page, ROOT), e))
            return m.group(0)

    return text, BLOCK.sub(one, text), problems


IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")


def figures(pages):
    """Problems with the figures: PNGs under docs/ that no page shows, images a page names that are missing."""
    problems, shown = [], set()
    for page in pages:
        for link in IMAGE.findall(open(page).read()):
            path = os.path.normpath(os.path.join(os.path.dirname(page), link))
            shown.add(path)
            if not os.path.isfile(path):
                problems.append("%s: no image %s" % (os.path.relpath(page, ROOT), link))
    for d, _, files in os.walk(os.path.join(ROOT, "docs")):
        for f in sorted(files):
            path = os.path.normpath(os.path.join(d, f))
            if f.endswith(".png") and path not in shown:
                problems.append("%s: referenced by no page" % os.path.relpath(path, ROOT))
    return problems


def main(argv):
    check = "--check" in argv
    pages = [a for a in argv if a != "--check"]
    if not pages:
        for d, _, files in os.walk(os.path.join(ROOT, "docs")):
            pages += [os.path.join(d, f) for f in sorted(files) if f.endswith(".md")]
    status = 0
    if check:
        for p in figures(pages):
            print("renderTables: error: " + p, file=sys.stderr)
            status = 1
    for page in sorted(pages):
        old, new, problems = render(page)
        for p in problems:
            print("renderTables: error: " + p, file=sys.stderr)
            status = 1
        if new != old:
            if check:
                print("renderTables: out of date: " + os.path.relpath(page, ROOT), file=sys.stderr)
                status = 1
            else:
                with open(page, "w") as f:
                    f.write(new)
                print("rewrote " + os.path.relpath(page, ROOT))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
