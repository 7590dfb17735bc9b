"""Log-log plots of the refinement study (scripts/refinement.sh): for each case, every
<case>_<quantity>.csv that `gsph validate --report` wrote, with its fitted power law
and a line of the expected order through the finest point. The fitted and expected orders are
read from the case's metrics (METRICS_JSONL), so the plot shows what the check judged.
Usage: refinement_plots.py REPORT_DIR METRICS_JSONL OUT_DIR"""
import argparse
import glob
import json
import os

from plot_common import plt, read_rows, save


def orders(metrics_jsonl):
    """{(case, quantity): (fitted, expected, band)} from the `.fitted_order` checks."""
    found = {}
    with open(metrics_jsonl) as handle:
        for raw in handle:
            if not raw.strip():
                continue
            case = json.loads(raw)
            for m in case["metrics"]:
                if m["name"].endswith(".fitted_order") and m.get("comparison") == "near":
                    quantity = m["name"][: -len(".fitted_order")]
                    found[(case["case"], quantity)] = (m["value"], m["target"], m["limit"])
    return found


def plot_case(case, paths, known, out_dir):
    figure, axes = plt.subplots(figsize=(6, 4.5))
    for path in paths:
        quantity = os.path.basename(path)[len("%s_" % case): -len(".csv")]
        rows = read_rows(path)
        resolution_name = list(rows[0].keys())[0]
        h = [float(row[resolution_name]) for row in rows]
        e = [float(row[quantity]) for row in rows]
        line, = axes.loglog(h, e, "o-", label=quantity)
        if (case, quantity) in known:
            fitted, expected, band = known[(case, quantity)]
            finest = min(range(len(h)), key=lambda i: h[i])
            xs = [min(h), max(h)]
            axes.loglog(xs, [e[finest] * (x / h[finest]) ** expected for x in xs], ":",
                        color=line.get_color(),
                        label="expected order %.3g ± %.2g (fitted %.3g)" % (expected, band, fitted))
        axes.set_xlabel(resolution_name)
    axes.set_ylabel("error")
    axes.set_title(case)
    axes.legend(fontsize=7)
    save(figure, os.path.join(out_dir, "%s.png" % case))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("report_dir")
    parser.add_argument("metrics_jsonl")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    known = orders(args.metrics_jsonl)
    by_case = {}
    for path in sorted(glob.glob(os.path.join(args.report_dir, "refinement_*.csv"))):
        name = os.path.basename(path)
        case = next((c for (c, q) in known if name.startswith(c + "_")), None)
        if case is not None:
            by_case.setdefault(case, []).append(path)
    for case, paths in by_case.items():
        plot_case(case, paths, known, args.out_dir)
    if not by_case:
        print("refinement_plots: no refinement CSV with a fitted order in %s" % args.report_dir)


if __name__ == "__main__":
    main()
