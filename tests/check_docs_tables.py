#!/usr/bin/env python3
"""docs/study-format.md documents what the code reads, from the same tables:

  check_docs_tables.py DRIVESWEEP SOURCE_DIR

- its parameter table (the rows whose first cell is a parameter's name in backticks, under
  "## Parameters") has one row per parameter `DRIVESWEEP list parameters` prints, in its order,
  with the same unit, allowed values, plausible range and default; no row for anything else;
- its metric table (under "## Metrics") has one row per metric `list metrics` prints, in its
  order, with the same unit; no row for anything else;
- every key of `DRIVESWEEP schema` (the property names at every level, but the parameter names
  the tables cover) is named in backticks somewhere on the page.

A parameter or metric added to the code without a row here fails, as does a rule changed in one
place only. Prints one line per difference and exits 1 if there is any."""
import json
import pathlib
import re
import subprocess
import sys


def listed(drivesweep, what):
    """The rows `list WHAT` prints, as {column: text}, sliced at the header's column starts."""
    out = subprocess.run([drivesweep, "list", what], capture_output=True, text=True,
                         check=True).stdout.split("\n")
    header = next(i for i, line in enumerate(out) if line.startswith("name "))
    starts = [m.start() for m in re.finditer(r"\S+", out[header])]
    names = out[header].split()
    rows = []
    for line in out[header + 2:]:
        if line.strip():
            cells = [line[a:b].strip() for a, b in zip(starts, starts[1:] + [None])]
            rows.append(dict(zip(names, cells)))
    return rows


def doc_rows(page, heading):
    """The table rows of the page's section `heading` whose first cell is `name`, as cells."""
    section = page.split(f"\n{heading}\n", 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in section.split("\n"):
        cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if cells and re.fullmatch(r"`[a-z0-9_]+`", cells[0]):
            rows.append([cells[0].strip("`")] + cells[1:])
    return rows


def compare(kind, printed, rows, columns, failures):
    names = [r["name"] for r in printed]
    documented = [r[0] for r in rows]
    for name in names:
        if name not in documented:
            failures.append(f"{kind} {name} (drivesweep list) has no row in docs/study-format.md")
    for name in documented:
        if name not in names:
            failures.append(f"docs/study-format.md has a row for {name}, not a {kind} drivesweep lists")
    if [n for n in documented if n in names] != [n for n in names if n in documented]:
        failures.append(f"docs/study-format.md's {kind}s are not in the order drivesweep lists them")
    by_name = {r[0]: r for r in rows}
    for p in printed:
        row = by_name.get(p["name"])
        if row is None:
            continue
        for i, column in enumerate(columns, 1):
            doc = row[i] if i < len(row) else "(none)"
            if doc != p[column]:
                failures.append(f"{kind} {p['name']}: {column} is {p[column]!r} in drivesweep list, "
                                f"{doc!r} in docs/study-format.md")


def schema_keys(node, skip, found):
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "properties":
                found.update(k for k in value if k not in skip)
            if key != "definitions":
                schema_keys(value, skip, found)
    elif isinstance(node, list):
        for value in node:
            schema_keys(value, skip, found)
    return found


def main():
    drivesweep, source = sys.argv[1], pathlib.Path(sys.argv[2])
    page = (source / "docs" / "study-format.md").read_text()
    failures = []
    parameters = listed(drivesweep, "parameters")
    compare("parameter", parameters, doc_rows(page, "## Parameters"),
            ["unit", "allowed", "plausible", "default"], failures)
    metrics = listed(drivesweep, "metrics")
    compare("metric", metrics, doc_rows(page, "## Metrics"), ["unit"], failures)
    schema = json.loads(subprocess.run([drivesweep, "schema"], capture_output=True, text=True,
                                       check=True).stdout)
    skip = {p["name"] for p in parameters}
    for key in sorted(schema_keys(schema, skip, set())):
        if f"`{key}`" not in page and f'"{key}"' not in page:
            failures.append(f"the study key {key} (drivesweep schema) is not named in "
                            "docs/study-format.md")
    for f in failures:
        print(f"  - {f}")
    if failures:
        print(f"{len(failures)} differences between drivesweep's tables and docs/study-format.md")
        return 1
    print(f"docs/study-format.md documents the {len(parameters)} parameters, {len(metrics)} "
          "metrics and every study key drivesweep reads")
    return 0


if __name__ == "__main__":
    sys.exit(main())
