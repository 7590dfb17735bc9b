"""Side-by-side plots of two revisions' validation report files (scripts/compare.sh): the
dam-break front and residual height and the hydrostatic pressure profile, each revision on one
figure. A plot whose CSV is absent from both directories (its case was not run) is skipped."""
import argparse
import glob
import os

from plot_common import plt, read_columns, save


def overlay(label_dirs, pattern, x_name, y_name, xlabel, ylabel, title, out):
    figure, axes = plt.subplots(figsize=(6, 4))
    drawn = False
    for (label, directory), style in zip(label_dirs, ("-", "--")):
        for path in sorted(glob.glob(os.path.join(directory, pattern))):
            columns = read_columns(path, [x_name, y_name])
            name = os.path.basename(path)[: -len(".csv")]
            axes.plot(columns[x_name], columns[y_name], style, label="%s: %s" % (label, name))
            drawn = True
    if not drawn:
        plt.close(figure)
        return
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    axes.set_title(title)
    axes.legend(fontsize=7)
    save(figure, out)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("base_dir", help="report directory of the base revision")
    parser.add_argument("new_dir", help="report directory of the working tree")
    parser.add_argument("--labels", nargs=2, default=["base", "now"])
    parser.add_argument("--out-dir", required=True)
    args = parser.parse_args()
    dirs = list(zip(args.labels, [args.base_dir, args.new_dir]))
    overlay(dirs, "dam_break_n*_front.csv", "T", "Z", "T = t sqrt(2 g / a)", "Z = front / a",
            "dam-break front", os.path.join(args.out_dir, "dam_break_front.png"))
    overlay(dirs, "dam_break_n*_height.csv", "tau", "H", "tau = t sqrt(g / a)", "H = height / (2a)",
            "dam-break residual height", os.path.join(args.out_dir, "dam_break_height.png"))
    overlay(dirs, "hydrostatic_pressure.csv", "z_m", "p_pa", "z (m)", "p (Pa)",
            "hydrostatic pressure (interior)", os.path.join(args.out_dir, "hydrostatic_pressure.png"))


if __name__ == "__main__":
    main()
