#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Checks the source tree against the layer rules of docs/DEVELOPING.md.

The rules are the page's two tables, read from it: which folders each
folder may include, and which folders alone may include a library. Every
#include of every source file in a layered folder is held against them,
and no source file may be longer than the page allows. Prints each
violation as FILE:LINE and exits 1 when there is one.
"""

import pathlib
import re
import sys

top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
page = (top / "docs/DEVELOPING.md").read_text()


def table(heading):
    """The rows of the first table after `heading`, as lists of cells."""
    at = page.find(heading)
    if at < 0:
        sys.exit(f"docs/DEVELOPING.md: no section '{heading}'")
    rows = []
    for line in page[at:].splitlines()[1:]:
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not set("".join(cells)) <= set("-: "):
                rows.append(cells)
        elif rows:
            break
    return rows[1:]  # without the header row


def names(cell):
    """`a/`, `b/` -> ["a", "b"]; the words in backticks of a cell."""
    return [n.rstrip("/") for n in re.findall(r"`([^`]+)`", cell)]


may_include = {}
for folder, includes, *_ in table("### Who includes whom"):
    may_include[names(folder)[0]] = set(names(includes))
owners = []  # (header pattern, folders that may include it)
for library, headers, folders in table("### Who includes which library"):
    for h in names(headers):
        owners.append((h, set(names(folders)), library))
limit = re.search(r"No source file is longer than (\d+) lines", page)
if not limit:
    sys.exit("docs/DEVELOPING.md: no line limit ('No source file is longer than N lines')")
max_lines = int(limit.group(1))



def matches(header, target):
    """`H5DS*`: a prefix; `toml++/`: a folder; else the header itself."""
    if header.endswith("*"):
        return target.startswith(header[:-1])
    if header.endswith("/"):
        return target.startswith(header)
    return target == header


problems = []
include_re = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
for folder in sorted(may_include):
    for path in sorted((top / folder).rglob("*")):
        if path.suffix not in (".cpp", ".hpp", ".h") or "build" in path.relative_to(top).parts:
            continue
        rel = path.relative_to(top)
        text = path.read_text().splitlines()
        if len(text) > max_lines:
            problems.append(f"{rel}: {len(text)} lines, more than {max_lines}")
        for n, line in enumerate(text, 1):
            m = include_re.match(line)
            if not m:
                continue
            kind, target = m.groups()
            if kind == '"':
                to = target.split("/")[0]
                if "/" in target and to != folder and to not in may_include[folder]:
                    problems.append(f"{rel}:{n}: {folder}/ includes {target}, but may include only "
                                    f"{', '.join(sorted(may_include[folder])) or 'nothing'}")
                continue
            for header, folders, library in owners:
                if matches(header, target) and folder not in folders:
                    problems.append(f"{rel}:{n}: {folder}/ includes <{target}> ({library}), which only "
                                    f"{', '.join(sorted(folders))} may include")

for p in problems:
    print(p)
checked = sum(1 for f in may_include for p in (top / f).rglob("*") if p.suffix in (".cpp", ".hpp", ".h"))
print(f"{checked} files in {len(may_include)} folders against docs/DEVELOPING.md: "
      f"{len(problems)} violation{'s' if len(problems) != 1 else ''}")
sys.exit(1 if problems else 0)
