#!/usr/bin/env python3
"""Renders results/mutation.md from scripts/mutation.sh's rows (docs/validation.md#mutation-testing).

usage: mutation_report.py ROWS.tsv MUTANT_DIR
ROWS.tsv: name, description, outcome (failing tests, "passed", "BUILD FAILED" or "NO TESTS RAN"),
seconds, revision. MUTANT_DIR/survivors.md gives a reason per surviving mutant as lines
"- `set/file`: reason"."""
import re
import sys

SETS = [
    ("bugs", "Bug mutants", "validation/mutants/bugs: the list, one plausible solver bug per module"),
    ("holdout", "Holdout bugs",
     "validation/mutants/holdout: plausible bugs written from the source alone, after the list and "
     "without looking at the tests, and never used to add a check"),
    ("harmless", "Harmless changes",
     "validation/mutants/harmless: changes a correct solver may make; every test must pass"),
]


def main():
    rows_path, mutant_dir = sys.argv[1], sys.argv[2]
    rows = []
    with open(rows_path) as f:
        for line in f:
            if line.strip():
                name, description, outcome, seconds, revision = line.rstrip("\n").split("\t")
                rows.append((name, description, outcome, int(seconds), revision))
    reasons = {}
    try:
        with open(f"{mutant_dir}/survivors.md") as f:
            for line in f:
                m = re.match(r"- `([^`]+)`: (.*)", line)
                if m:
                    reasons[m.group(1)] = m.group(2)
    except FileNotFoundError:
        pass

    out = ["# Mutation testing", "",
           "Written by `scripts/mutation.sh` from `results/mutation/rows.tsv`; how to read it: "
           "docs/validation.md#mutation-testing. Each entry is applied alone to the source, the "
           "tree is rebuilt and the CI test selection runs (`ctest -LE \"known_failure|long\"`, "
           "the sanitizer stage left out). Failing tests are listed in ctest's order.", ""]
    revisions = sorted({r[4] for r in rows})
    out.append(f"Source revision(s) of these rows: {', '.join(revisions)}. "
               f"Total time {sum(r[3] for r in rows) / 3600:.2f} h.")
    out.append("")
    out += ["| set | entries | killed | survived | invalid (build failed / no tests) |",
            "|---|---|---|---|---|"]
    for key, title, _ in SETS:
        group = [r for r in rows if r[0].startswith(key + "/")]
        if not group:
            continue
        killed = sum(1 for r in group if is_killed(r[2]))
        invalid = sum(1 for r in group if r[2] in ("BUILD FAILED", "NO TESTS RAN"))
        survived = len(group) - killed - invalid
        valid = len(group) - invalid
        share = f" ({100 * killed / valid:.0f} %)" if valid else ""
        out.append(f"| {title} | {len(group)} | {killed}{share} | {survived} | {invalid} |")
    out.append("")
    out.append("For harmless changes \"killed\" means a false alarm: every one should survive.")
    out.append("")

    for key, title, blurb in SETS:
        group = [r for r in rows if r[0].startswith(key + "/")]
        if not group:
            continue
        out += [f"## {title}", "", blurb + ".", "",
                "| entry | change | failing tests | s |", "|---|---|---|---|"]
        for name, description, outcome, seconds, _ in group:
            shown = outcome if not is_killed(outcome) else ", ".join(
                f"`{t}`" for t in outcome.split(" (first")[0].split())
            if outcome == "passed":
                shown = "SURVIVED" if key != "harmless" else "all passed"
            out.append(f"| `{name.split('/', 1)[1]}` | {description} | {shown} | {seconds} |")
        out.append("")
        survivors = [r for r in group if r[2] == "passed" and key != "harmless"]
        if survivors:
            out += ["Survivors:", ""]
            for name, *_ in survivors:
                out.append(f"- `{name}`: {reasons.get(name, 'no reason recorded yet')}")
            out.append("")
    print("\n".join(out))


def is_killed(outcome):
    return outcome not in ("passed", "BUILD FAILED", "NO TESTS RAN")


if __name__ == "__main__":
    main()
