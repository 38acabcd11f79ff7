#!/usr/bin/env python3
"""Checks every #include "..." of libsph/, solvers/ and utilities/ against libsph/layers.txt.

A file of libsph/F may include F's own headers and those of the folders F uses, directly or
through them; an application (solvers/X, utilities/X) may include libsph's folders through
`application` and files of its own folder, never another application's. Every folder of libsph/
needs a row, and a row may use only folders listed above it (no cycle). Prints one line per
broken rule and exits 1 if there is any.

usage: checkLayers.py SOURCE_DIR
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
GENERATED = {"sph": "core"}   # build/libsph/generated/sph/version.hpp belongs to core


def read_table(path):
    rows, problems = {}, []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        m = re.match(r"^([A-Za-z]+)\s+([A-Za-z]+)\s*:(.*)$", line)
        if not m:
            problems.append(f"{path}:{number}: cannot read '{line}'")
            continue
        folder, uses = m.group(1), m.group(3).split()
        for use in uses:
            if use not in rows:
                problems.append(f"{path}:{number}: {folder} uses '{use}', which is not a folder listed above it")
        rows[folder] = uses
    return rows, problems


def closure(rows, folder):
    seen, todo = {folder}, list(rows.get(folder, []))
    while todo:
        f = todo.pop()
        if f not in seen:
            seen.add(f)
            todo.extend(rows.get(f, []))
    return seen


def main(root):
    root = pathlib.Path(root)
    table = root / "libsph" / "layers.txt"
    rows, problems = read_table(table)
    libFolders = sorted(p.name for p in (root / "libsph").iterdir() if p.is_dir())
    for f in libFolders:
        if f not in rows:
            problems.append(f"{table}: libsph/{f}/ has no row")

    def check(path, owner, allowed, what):
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            name = m.group(1)
            where = f"{path.relative_to(root)}:{number}"
            if ".." in pathlib.PurePosixPath(name).parts:
                problems.append(f"{where}: includes \"{name}\": no include climbs out with '..'")
            elif "/" not in name:
                if not (path.parent / name).exists():
                    problems.append(f"{where}: includes \"{name}\", which is not a file of {owner}")
            else:
                top = name.split("/")[0]
                top = GENERATED.get(top, top)
                if top not in allowed:
                    problems.append(f"{where}: includes \"{name}\": {what} may include only "
                                    + " ".join(sorted(allowed)))

    sources = ("*.hpp", "*.cpp", "*.h", "*.in")
    for f in libFolders:
        allowed = closure(rows, f)
        for pattern in sources:
            for path in sorted((root / "libsph" / f).rglob(pattern)):
                check(path, f"libsph/{f}", allowed, f"libsph/{f}")
    for group in ("solvers", "utilities"):
        allowed = closure(rows, group) - {group}
        for app in sorted(p for p in (root / group).iterdir() if p.is_dir()):
            for pattern in sources:
                for path in sorted(app.rglob(pattern)):
                    check(path, f"{group}/{app.name}", allowed, f"{group}/{app.name}")

    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) break the layers of libsph/layers.txt (docs/architecture.md)")
        return 1
    print(f"every include follows libsph/layers.txt ({len(libFolders)} folders of libsph)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]))
