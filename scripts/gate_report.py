#!/usr/bin/env python3
"""Renders results/gate.md from results/gate/rows.tsv (written by scripts/gate_rates.sh)."""
import os
import re
import sys
from collections import defaultdict

FIELDS = ["change", "set", "description", "exit", "summary", "failing_rows", "stopped",
          "source", "baseline", "cases_id", "seconds", "cases"]


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip():
                rows.append(dict(zip(FIELDS, line.rstrip("\n").split("\t"))))
    return rows


def largest_round_off_growth(change, log_dir="build/gate-logs"):
    """The largest growth of a round-off row in the change's log (scripts/gate_rates.sh keeps it)."""
    path = os.path.join(log_dir, change.replace("/", "_") + ".log")
    if not os.path.exists(path):
        return None
    growth = [float(g) for g in re.findall(r"round-off row: largest \|value\| x([0-9.e+-]+)", open(path).read())]
    return max(growth) if growth else None


def failing(row):
    return row["exit"] != "0"


def only_flaky(row):
    """Caught only through FLAKY rows: a check that straddles its limit fails whatever the change."""
    rows = [x for x in row["failing_rows"].split("; ") if x and x != "none"]
    return bool(rows) and all(x.endswith("(FLAKY)") for x in rows)


def size_of(change):
    m = re.search(r"-(\d+)pct\.patch$", change)
    return int(m.group(1)) if m else None


def main():
    rows = read_rows(sys.argv[1])
    harmless = [r for r in rows if r["set"] == "harmless"]
    graded = [r for r in rows if r["set"] == "graded"]
    out = ["# Gate rates", "",
           "Written by `scripts/gate_rates.sh` (docs/validation.md#gate-rates): each change is applied "
           "to the source, gsph rebuilt, and `gsph validate --baseline --fail-fast` run on the case "
           "list against the baseline; exit 1 (a REGRESSION or a FLAKY row) is an alarm. A harmless "
           "change that raises one is a false alarm; a graded bug that raises none is missed.", ""]
    trees = sorted({(r["source"], r["baseline"], r["cases"]) for r in rows})
    for source, baseline, cases in trees:
        out.append(f"- source tree `{source}`, baseline `{baseline}`, cases: {cases}")
    out.append("")
    alarms = sum(failing(r) for r in harmless)
    growths = [g for g in (largest_round_off_growth(r["change"]) for r in harmless) if g is not None]
    out += ["## Harmless changes", "",
            f"False alarms: **{alarms} of {len(harmless)}**."]
    if growths:
        out.append(f"The largest growth of a round-off row (exact value zero) under a harmless change: "
                   f"{max(growths):.2g}x (the gate allows 100x).")
    out += ["", "| change | what it does | gate | verdicts | rows that failed the gate | largest round-off growth | s |",
            "|---|---|---|---|---|---|---|"]
    for r in harmless:
        verdict = "**alarm**" if failing(r) else "pass"
        g = largest_round_off_growth(r["change"])
        out.append(f"| {r['change']} | {r['description']} | {verdict} | {r['summary']} | "
                   f"{r['failing_rows']} | {'—' if g is None else f'{g:.2g}x'} | {r['seconds']} |")
    out += ["", "## Graded bugs", ""]
    by_size = defaultdict(lambda: [0, 0, 0])
    for r in graded:
        s = size_of(r["change"])
        by_size[s][0] += failing(r) and not only_flaky(r)
        by_size[s][1] += failing(r) and only_flaky(r)
        by_size[s][2] += 1
    for s in sorted(k for k in by_size if k is not None):
        caught, by_flaky, n = by_size[s]
        out.append(f"- {s} %: caught **{caught} of {n}** by a REGRESSION"
                   + (f"; {by_flaky} more only through a FLAKY row (not counted: such a row fails "
                      f"under harmless changes too)" if by_flaky else ""))
    out += ["", "| change | what it does | gate | rows that failed the gate (first member that failed "
            "for sure) | s |", "|---|---|---|---|---|"]
    for r in sorted(graded, key=lambda r: (re.sub(r"-\d+pct", "", r["change"]), size_of(r["change"]) or 0)):
        verdict = ("caught (FLAKY row only)" if only_flaky(r) else "caught") if failing(r) else "**missed**"
        stop = "" if r["stopped"] == "every member ran" else f" (stopped at {r['stopped']})"
        out.append(f"| {r['change']} | {r['description']} | {verdict} | {r['failing_rows']}{stop} | "
                   f"{r['seconds']} |")
    print("\n".join(out))


if __name__ == "__main__":
    main()
