#!/usr/bin/env python3
"""Every block of program output in README.md and docs/*.md is what drivesweep prints today.

  check_docs_console.py [--update] DRIVESWEEP SOURCE_DIR WORK_DIR

The rule for a fenced block (```INFO ... ```, at the margin: an indented one fails):
- INFO `json`, `sh` or `text` (a study excerpt, commands to type, a synopsis) is not output;
- any other block (`console`, `markdown`, or no INFO at all) is output and must follow, on the
  line just before its opening fence, a marker that says what printed it:

    <!-- output: drivesweep ARGS... -->           the block is everything the command prints,
    <!-- output, exit N: drivesweep ARGS... -->   stdout and stderr as they interleave, with
                                                  exit code 0 (or N); an optional first block
                                                  line `$ drivesweep ARGS...` must repeat it
    <!-- excerpt of PATH from "START" to "END": drivesweep ARGS... -->
                                                  the block is the file PATH that the command
                                                  wrote, from the line START up to the line END

ARGS may chain commands, `drivesweep init x && drivesweep run x.json`: they run in order in the
same folder (a later one reads what an earlier one wrote), each while the one before it exited 0,
and the block shows each command's line `$ drivesweep ...` followed by what it printed; the exit
code is the last run's.

A `json` block may follow `<!-- part of: FILE -->`: each of its top-level keys holds in FILE (a
repository path) what the block shows.

Each command runs once, however many blocks show it, in a folder of its own under WORK_DIR in
which `studies`, `parts` and `tests` lead to the repository's (so a study is given by its
repository path and the output folders land in WORK_DIR). A marker without its block, a block
without its marker and a block that differs from the output each fail, with a diff. --update
writes the outputs into the blocks instead (for a docs change that follows the code; read the
diff before committing it).

The one line that depends on the CPU that runs the check, the batch kernel in use (validate's
`Lanes: ...`, --version's `lanes: ...`), is compared as an AVX-512 machine prints it: the docs
show that machine's line, and this machine's is put in its place before the comparison.

Then the checks of figures that the prose states (each names its page): the spec's design's
rank among shear-force-sweep.json's feasible designs, counted from results.json's candidates,
and the NLopt cost table's model evaluations.

Exits 1 on any failure, listing all."""
import difflib
import json
import os
import pathlib
import re
import shlex
import subprocess
import sys

NOT_OUTPUT = {"json", "sh", "text"}
FENCE = re.compile(r"^(\s*)```(\S*)\s*$")
MARKER = re.compile(r"^<!-- (output|excerpt|part of)\b(.*) -->$")
OUTPUT = re.compile(r"^(?:, exit (\d+))?: (drivesweep .+)$")
EXCERPT = re.compile(r'^ of (\S+) from "([^"]+)" to "([^"]+)": (drivesweep .+)$')
PART_OF = re.compile(r"^: (\S+)$")
# The kernel-in-use line, and what an AVX-512 machine prints there (the docs show that one).
LANES_LINE = re.compile(r"^(Lanes|lanes): .*$", re.MULTILINE)
AVX512_LANES = "avx512 (the fastest of baseline, avx2, avx512 on this CPU)"


class Runner:
    """Runs each distinct command once, in its own folder, and keeps what it printed."""

    def __init__(self, drivesweep, source, work):
        self.drivesweep, self.source, self.work = drivesweep, source, work
        self.runs = {}

    def run(self, command):
        if command not in self.runs:
            folder = self.work / f"run-{len(self.runs) + 1}"
            folder.mkdir(parents=True)
            for name in ("studies", "parts", "tests"):
                (folder / name).symlink_to(self.source / name, target_is_directory=True)
            steps = command.split(" && ")
            rc, printed = 0, []
            for step in steps:
                args = shlex.split(step)
                if args[0] != "drivesweep":
                    rc, printed = 2, [f"not a drivesweep command: {step}"]
                    break
                result = subprocess.run([self.drivesweep] + args[1:], cwd=folder,
                                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        text=True, timeout=600)
                rc = result.returncode
                output = LANES_LINE.sub(lambda m: f"{m.group(1)}: {AVX512_LANES}", result.stdout)
                printed.append(f"$ {step}\n{output}" if len(steps) > 1 else output)
                if rc != 0:
                    break
            self.runs[command] = (rc, "".join(printed), folder)
        return self.runs[command]

    @staticmethod
    def chained(command):
        """Whether the command is several, whose output shows each one's command line."""
        return " && " in command


def blocks(text):
    """(marker line or None, info, first body line index, end fence index) of each fenced block."""
    lines = text.split("\n")
    found, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        if m.group(1):
            raise ValueError(f"line {i + 1}: an indented fenced block; put it at the margin")
        end = next((j for j in range(i + 1, len(lines)) if lines[j].strip() == "```"), None)
        if end is None:
            raise ValueError(f"line {i + 1}: a fenced block that never closes")
        marker = lines[i - 1] if i > 0 and MARKER.match(lines[i - 1]) else None
        found.append((marker, m.group(2), i + 1, end))
        i = end + 1
    return lines, found


def diff(expected, actual):
    return "\n".join(difflib.unified_diff(expected.split("\n"), actual.split("\n"), "page",
                                          "printed", lineterm="", n=1))


def expected_output(runner, marker, failures, where):
    """What the marker says the block must hold, or None after a failure."""
    kind, rest = MARKER.match(marker).groups()
    if kind == "output":
        m = OUTPUT.match(rest)
        if not m:
            failures.append(f"{where}: a malformed marker: {marker}")
            return None
        exit_code, command = int(m.group(1) or 0), m.group(2)
        rc, out, _ = runner.run(command)
        if rc != exit_code:
            failures.append(f"{where}: `{command}` exited {rc}, not {exit_code}:\n{out}")
            return None
        # A chain's output carries its command lines itself: no optional first `$` line.
        return (None if runner.chained(command) else command), out.rstrip("\n")
    m = EXCERPT.match(rest)
    if kind != "excerpt" or not m:
        failures.append(f"{where}: a malformed marker: {marker}")
        return None
    path, start, end, command = m.groups()
    rc, out, folder = runner.run(command)
    file = folder / path
    if rc != 0 or not file.is_file():
        failures.append(f"{where}: `{command}` exited {rc} and wrote no {path}:\n{out}")
        return None
    lines = file.read_text().split("\n")
    if start not in lines or end not in lines[lines.index(start):]:
        failures.append(f"{where}: {path} has no line {start!r} followed by {end!r}")
        return None
    first = lines.index(start)
    last = lines.index(end, first)
    return None, "\n".join(lines[first:last]).rstrip("\n")


def check_part_of(source, marker, body, failures, where):
    m = PART_OF.match(MARKER.match(marker).group(2))
    file = source / m.group(1) if m else None
    if not file or not file.is_file():
        failures.append(f"{where}: a malformed marker or a missing file: {marker}")
        return
    whole, shown = json.loads(file.read_text()), json.loads(body)
    for key, value in shown.items():
        if whole.get(key) != value:
            failures.append(f"{where}: {m.group(1)} does not hold the block's \"{key}\"")


def check_page(runner, page, update, failures):
    name = page.relative_to(runner.source).as_posix()
    text = page.read_text()
    try:
        lines, found = blocks(text)
    except ValueError as e:
        failures.append(f"{name}: {e}")
        return
    claimed = {start - 2 for marker, _, start, _ in found if marker}
    for i, line in enumerate(lines):
        if MARKER.match(line) and i not in claimed:
            failures.append(f"{name}:{i + 1}: a marker with no fenced block right after it")
    for marker, info, start, end in reversed(found):  # reversed: --update keeps earlier indices
        where = f"{name}:{start - 1}"
        body = "\n".join(lines[start:end])
        if info in NOT_OUTPUT:
            if marker and marker.startswith("<!-- part of") and info == "json":
                check_part_of(runner.source, marker, body, failures, where)
            elif marker:
                failures.append(f"{where}: a ```{info} block is not output; its marker is wrong here")
            continue
        if not marker or marker.startswith("<!-- part of"):
            failures.append(f"{where}: a ```{info} block of output with no marker saying what "
                            "printed it (or tag a block that is not output json, sh or text)")
            continue
        expected = expected_output(runner, marker, failures, where)
        if expected is None:
            continue
        command, out = expected
        shown = body
        prompt = f"$ {command}" if command else None
        if command and body.startswith("$ "):
            first, _, shown = body.partition("\n")
            if first != prompt:
                failures.append(f"{where}: the block's command line {first!r} is not its marker's")
        if update:
            new = ([prompt] if command and body.startswith("$ ") else []) + out.split("\n")
            lines[start:end] = new
        elif shown != out:
            failures.append(f"{where}: the block is not what `{command or marker}` prints:\n"
                            + diff(shown, out))
    if update:
        page.write_text("\n".join(lines))


def ordinal(n):
    suffix = "th" if n % 100 // 10 == 1 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def prose_words(path):
    """The page's text outside fenced blocks, its whitespace runs as single spaces."""
    lines, found = blocks(path.read_text())
    for _, _, start, end in reversed(found):
        del lines[start - 1:end + 1]
    return " ".join(" ".join(lines).split())


def check_spec_rank(runner, failures):
    """README's rank of the spec's design, counted here from every feasible candidate; the
    console's baseline line (the study's baseline is the spec's design) must give it too."""
    rc, out, folder = runner.run(
        "drivesweep run studies/shear-force-sweep.json --top 1000 --quiet --out all")
    results = json.loads((folder / "all" / "results.json").read_text())
    feasible = results["counts"]["feasible"]
    if len(results["candidates"]) != feasible:
        failures.append("shear-force-sweep.json: not every feasible design is in --top 1000")
        return
    spec = {"front_wheel_diameter_in": 2.5, "rear_wheel_diameter_in": 3.5,
            "front_pulley_teeth": 20, "rear_pulley_teeth": 28, "current_limit_a": 80}
    ranks = [c["rank"] for c in results["candidates"]
             if all(c["parameters"][k] == v for k, v in spec.items())]
    if len(ranks) != 1:
        failures.append(f"shear-force-sweep.json: the spec's design is {len(ranks)} candidates")
        return
    said = f"ranks {ordinal(ranks[0])} of the {feasible}"
    if said not in prose_words(runner.source / "README.md"):
        failures.append(f"README.md does not say the spec's design {said}")
    _, console, _ = runner.run("drivesweep run studies/shear-force-sweep.json --top 5 --quiet")
    line = f"\nBaseline (shear-force.json): feasible; {said} feasible designs\n"
    if line not in console:
        failures.append(f"the console does not rank the baseline: {line.strip()}")


def check_nlopt_costs(runner, failures):
    """docs/nlopt-search.md's cost table: the model evaluations each shipped search prints."""
    page = runner.source / "docs" / "nlopt-search.md"
    for study, row in (("shear-force-optimize.json", "minimise time over 16 ft"),
                       ("top-speed-under-traction-optimize.json", "maximise top speed")):
        _, out, _ = runner.run(f"drivesweep run studies/{study} --quiet")
        m = re.search(r"Cost: ([0-9]+) model evaluations", out)
        if not m:
            failures.append(f"{study} printed no cost line:\n{out}")
        elif f"| `{study}` ({row}) | {m.group(1)} |" not in page.read_text():
            failures.append(f"docs/nlopt-search.md's cost table does not give {study}'s "
                            f"{m.group(1)} model evaluations")


def main():
    args = sys.argv[1:]
    update = args[:1] == ["--update"]
    drivesweep, source, work = args[1:] if update else args
    source, work = pathlib.Path(source).resolve(), pathlib.Path(work)
    if work.exists():
        subprocess.run(["rm", "-rf", str(work)], check=True)
    work.mkdir(parents=True)
    runner = Runner(os.path.abspath(drivesweep), source, work)
    failures = []
    for page in [source / "README.md"] + sorted((source / "docs").glob("*.md")):
        check_page(runner, page, update, failures)
    check_spec_rank(runner, failures)
    check_nlopt_costs(runner, failures)
    for f in failures:
        print(f"  - {f}")
    if failures:
        print(f"{len(failures)} doc blocks or figures differ from what drivesweep prints")
        return 1
    print(f"checked {len(runner.runs)} commands' output against the docs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
