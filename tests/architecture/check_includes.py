#!/usr/bin/env python3
"""Checks every `#include "..."` of the tree against the layer order.

The layer order is the table in docs/architecture.md between the markers
`<!-- layer order begin -->` and `<!-- layer order end -->`: one row per
module, bottom layer first, each naming the modules it may use. A module may
include its own headers, those of the modules it may use, and through them
whatever those may use. The check fails naming the file and line of every
include against the order, and every top-level folder holding C++ code
(.h, .cc, .h.in, .cc.in) that the order does not name. Modules the order
names but the tree does not have yet are fine.

  check_includes.py --source=DIR [--build=DIR]
"""

import argparse
import os
import re
import sys

ORDER_DOC = "docs/architecture.md"
ORDER_BEGIN = "<!-- layer order begin -->"
ORDER_END = "<!-- layer order end -->"
CPP_SUFFIXES = (".h", ".cc", ".h.in", ".cc.in")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
MODULE_CELL = re.compile(r"^`([a-z_][a-z0-9_]*)/`$")


class OrderError(Exception):
    """The layer order itself is malformed."""


def module_name(cell, where):
    match = MODULE_CELL.match(cell.strip())
    if not match:
        raise OrderError(f"{where}: expected a module as `name/`, got {cell!r}")
    return match.group(1)


def read_order(text, where=ORDER_DOC):
    """The modules in table order and what each may use, directly.

    Every module a row may use must have a row above it, so the table is a
    real layering: it can hold no cycle.
    """
    lines = text.splitlines()
    try:
        begin = lines.index(ORDER_BEGIN)
        end = lines.index(ORDER_END)
    except ValueError:
        raise OrderError(f"{where}: no {ORDER_BEGIN} ... {ORDER_END} table")
    may_use = {}
    for number, line in enumerate(lines[begin + 1:end], begin + 2):
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if len(cells) < 3 or cells[0] in ("module", "") or set(cells[0]) <= set("-:"):
            continue
        row = f"{where}:{number}"
        name = module_name(cells[0], row)
        if name in may_use:
            raise OrderError(f"{row}: module {name}/ has a second row")
        uses = []
        if cells[1] not in ("-", "nothing"):
            for cell in cells[1].split(","):
                used = module_name(cell, row)
                if used not in may_use:
                    raise OrderError(
                        f"{row}: {name}/ may use {used}/, which has no row "
                        "above it (the order would point upward)")
                uses.append(used)
        may_use[name] = uses
    if not may_use:
        raise OrderError(f"{where}: the layer order table has no rows")
    return may_use


def allowed_modules(may_use):
    """Each module with everything it may include: itself and, through the
    modules it may use, whatever those may use."""
    allowed = {}
    for name, uses in may_use.items():  # rows come bottom up
        allowed[name] = {name}.union(*(allowed[u] for u in uses))
    return allowed


def is_build_tree(path):
    return os.path.exists(os.path.join(path, "CMakeCache.txt"))


def source_files(source, build):
    """Top-level folder -> its C++ files (paths relative to `source`)."""
    skip = {os.path.realpath(build)} if build else set()
    folders = {}
    for top in sorted(os.listdir(source)):
        path = os.path.join(source, top)
        if (top.startswith(".") or not os.path.isdir(path)
                or os.path.realpath(path) in skip or is_build_tree(path)):
            continue
        files = []
        for root, dirs, names in os.walk(path):
            dirs[:] = sorted(d for d in dirs if not d.startswith(".")
                             and not is_build_tree(os.path.join(root, d)))
            for name in sorted(names):
                if name.endswith(CPP_SUFFIXES):
                    files.append(os.path.relpath(os.path.join(root, name),
                                                 source))
        folders[top] = files
    return folders


def check(source, build=None):
    """Every problem found, as lines "path:line: what"."""
    with open(os.path.join(source, ORDER_DOC), encoding="utf-8") as f:
        may_use = read_order(f.read())
    allowed = allowed_modules(may_use)
    folders = source_files(source, build)
    problems = []

    def module_of(path):
        return path.split("/", 1)[0]

    unknown = set()
    for path in (p for files in folders.values() for p in files):
        module = module_of(path)
        if module not in allowed:
            if module not in unknown:
                unknown.add(module)
                problems.append(
                    f"{module}/: holds C++ code ({path}) but the layer order "
                    f"in {ORDER_DOC} has no row for it")
            continue
        with open(os.path.join(source, path), encoding="utf-8",
                  errors="replace") as f:
            lines = f.read().splitlines()
        for number, line in enumerate(lines, 1):
            match = INCLUDE.match(line)
            if not match or "/" not in match.group(1):
                continue  # a file beside this one: the same module
            header = match.group(1)
            top = header.split("/", 1)[0]
            if top not in may_use and top not in folders:
                continue  # a third-party library's header
            target = module_of(header)
            if target in allowed[module]:
                continue
            uses = ", ".join(sorted(allowed[module] - {module})) or "nothing"
            problems.append(
                f'{path}:{number}: #include "{header}": {module}/ may not use '
                f"{target}/ (the layer order lets it use: {uses})")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--source", required=True,
                        help="the source tree's top folder")
    parser.add_argument("--build", help="a build folder inside it to skip")
    args = parser.parse_args()
    try:
        problems = check(args.source, args.build)
    except OrderError as error:
        print(error)
        return 1
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} problem(s); the layer order and what each "
              f"module may use are in {ORDER_DOC}")
        return 1
    print(f"every include follows the layer order of {ORDER_DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
