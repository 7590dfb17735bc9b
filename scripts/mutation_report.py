#!/usr/bin/env python3
"""Renders results/mutation.md from scripts/mutation.sh's rows (docs/validation.md#mutation-testing).

usage: mutation_report.py ROWS.tsv MUTANT_DIR
ROWS.tsv columns: entry, description, outcome (the failing tests, "passed", "BUILD FAILED" or
"NO TESTS RAN"), seconds, source tree id, mode (full: every failing test; fast: the run stopped at
the first failure). MUTANT_DIR/survivors.md gives a reason per surviving entry as lines
"- `set/file`: reason". Entries of MUTANT_DIR without a row are listed as not run."""
import glob
import os
import re
import sys

SETS = [
    ("bugs", "Bug mutants", "`validation/mutants/bugs/`: the list, plausible solver bugs covering every module"),
    ("holdout", "Holdout bugs",
     "`validation/mutants/holdout/`: plausible bugs written after the list from the source alone, "
     "without looking at the tests, and never used to add or change a check"),
    ("graded", "Graded bugs",
     "`validation/mutants/graded/`: bugs of 1, 3 and 10 % (gravity, viscosity, kernel normalisation, "
     "wall volume, both solves' tolerances, the time step), also measured by the gate "
     "(results/gate.md)"),
    ("harmless", "Harmless changes",
     "`validation/mutants/harmless/`: changes a correct solver may make; every test must pass"),
]
INVALID = ("BUILD FAILED", "NO TESTS RAN")


def is_killed(outcome):
    return outcome not in ("passed",) + INVALID


def main():
    rows_path, mutant_dir = sys.argv[1], sys.argv[2]
    rows = {}
    with open(rows_path) as f:
        for line in f:
            if line.strip():
                name, description, outcome, seconds, source, mode = line.rstrip("\n").split("\t")
                rows[name] = (description, outcome, int(seconds), source, mode)
    reasons = {}
    path = os.path.join(mutant_dir, "survivors.md")
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                m = re.match(r"- `([^`]+)`: (.*)", line)
                if m:
                    reasons[m.group(1)] = m.group(2)

    entries = {key: sorted(os.path.relpath(p, mutant_dir)
                           for p in glob.glob(os.path.join(mutant_dir, key, "*"))
                           if p.endswith((".patch", ".env")))
               for key, _, _ in SETS}
    out = ["# Mutation testing", "",
           "Written by `scripts/mutation.sh` from `results/mutation/rows.tsv`; what it measures and "
           "how to read it: docs/validation.md#mutation-testing. Each entry is applied alone, the tree "
           "is rebuilt and the CI test selection runs (`ctest -LE \"known_failure|long\"`; the "
           "sanitizer stage is not part of it). Mode `full` lists every failing test; `fast` stopped "
           "at the first failure (unit tests, then the validation cases of seconds, then the "
           "minute-scale ones), so it names only the first to fail, or two that failed together; a "
           "`fast` row that passed ran every test, as a `full` one does.", ""]
    sources = sorted({r[3] for r in rows.values()})
    out.append(f"Source trees of these rows (column `source`: `git ls-tree HEAD src validation cmake "
               f"CMakeLists.txt`, hashed): {', '.join(sources)}; a summary over rows of different trees "
               f"mixes revisions of the suite. Time of the rows: "
               f"{sum(r[2] for r in rows.values()) / 3600:.2f} h on 2 cores.")
    counts = {}
    for r in rows.values():
        counts[r[3]] = counts.get(r[3], 0) + 1
    if len(counts) > 1:
        main_source = max(counts, key=counts.get)
        later = sorted(n for n, r in rows.items() if r[3] != main_source)
        out.append("")
        out.append(f"Most rows are of {main_source}; re-measured on another tree (after a check was added "
                   f"or a test fixed): {', '.join('`' + n + '`' for n in later)}. Their earlier outcome is "
                   f"in validation/mutants/survivors.md and docs/validation.md#mutation-testing.")
    out += ["", "| set | entries | run | killed | survived | invalid (build failed / no tests) |",
            "|---|---|---|---|---|---|"]
    for key, title, _ in SETS:
        run = [rows[n] for n in entries[key] if n in rows]
        killed = sum(1 for r in run if is_killed(r[1]))
        invalid = sum(1 for r in run if r[1] in INVALID)
        valid = len(run) - invalid
        share = f" ({100 * killed / valid:.0f} %)" if valid else ""
        out.append(f"| {title} | {len(entries[key])} | {len(run)} | {killed}{share} | "
                   f"{valid - killed} | {invalid} |")
    out += ["", "For harmless changes a kill is a false alarm: every one should survive.", ""]

    for key, title, blurb in SETS:
        out += [f"## {title}", "", blurb + ".", "",
                "| entry | change | failing tests | mode | source | s |", "|---|---|---|---|---|---|"]
        survivors = []
        for name in entries[key]:
            short = name.split("/", 1)[1]
            if name not in rows:
                with open(os.path.join(mutant_dir, name)) as f:
                    description = f.readline()[2:].strip()
                out.append(f"| `{short}` | {description} | not run yet | | | |")
                continue
            description, outcome, seconds, source, mode = rows[name]
            if outcome == "passed":
                shown = "all passed" if key == "harmless" else "**SURVIVED**"
                if key != "harmless":
                    survivors.append(name)
            elif outcome in INVALID:
                shown = outcome
            else:
                shown = ", ".join(f"`{t}`" for t in outcome.split())
                if key == "harmless":
                    shown = "**FALSE ALARM**: " + shown
            out.append(f"| `{short}` | {description} | {shown} | {mode} | {source} | {seconds} |")
        out.append("")
        if survivors:
            out += ["Survivors:", ""]
            out += [f"- `{n}`: {reasons.get(n, 'no reason recorded yet')}" for n in survivors]
            out.append("")
    print("\n".join(out))


if __name__ == "__main__":
    main()
