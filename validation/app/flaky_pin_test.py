#!/usr/bin/env python3
"""A known FLAKY check, pinned (docs/validation.md#baseline): `gsph validate --baseline FILE CASE`
must fail the gate through exactly the named rows, each FLAKY in at most the pinned number of the 9
members. It fails when another row fails the gate, when a pinned row fails in more members, and when
a pinned row is fixed (then take it off the pin and put the case back into gate_cases.txt).

usage: flaky_pin_test.py GSPH BASELINE CASE METRIC=MAX_FAILING_MEMBERS...
"""
import re
import subprocess
import sys


def main():
    gsph, baseline, case = sys.argv[1:4]
    pins = dict(p.split("=") for p in sys.argv[4:])
    run = subprocess.run([gsph, "validate", "--baseline", baseline, case], capture_output=True, text=True)
    print(run.stdout)
    if run.returncode not in (0, 1):
        print(run.stderr, file=sys.stderr)
        return 1
    loud = {}
    for line in run.stdout.splitlines():
        m = re.match(r"^\| (\S+) \| (\S+)(?: \(reported\))? \|.*\| \*\*(REGRESSION|FLAKY)\*\* \|$", line)
        if m:
            failing = re.search(r"fails in (\d+) of (\d+) members", line)
            loud[m.group(2)] = (m.group(3), int(failing.group(1)) if failing else None)
    status = 0
    for metric, (verdict, failing) in loud.items():
        if metric not in pins:
            print(f"FAIL: {case}.{metric} is a {verdict}, not a pinned flaky row")
            status = 1
        elif verdict != "FLAKY" or failing is None or failing > int(pins[metric]):
            print(f"FAIL: {case}.{metric}: {verdict}, failing in {failing} members (pin: FLAKY in at most {pins[metric]})")
            status = 1
        else:
            print(f"pinned: {case}.{metric} FLAKY in {failing} members (pin: at most {pins[metric]})")
    for metric in pins:
        if metric not in loud:
            print(f"FAIL: {case}.{metric} no longer fails the gate: take it off the pin")
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
