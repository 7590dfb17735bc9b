"""The largest particle speed per step of the bench dam breaks against the scene's physical speeds
(free fall from the column's height, sqrt(2 g H), and Ritter's dam-break front speed, 2 sqrt(g H)),
with the reference implementation's histories where given (measured separately).

usage: speed_history.py OUT_PREFIX NAME=STATS_CSV... [--reference NAME=CSV...]
Our runs are stats.csv files (time_s, dt_s, max_speed_m_s); a reference CSV has the columns
t_s, dt_s, vmax_m_s. Writes OUT_PREFIX.png and OUT_PREFIX.md (a table per run)."""
import math
import sys

from plot_common import plt, read_columns, save

GRAVITY_M_S2 = 9.81
COLUMN_HEIGHT_M = 1.0  # the water block of cases/bench/dam_break_*.json
FREE_FALL_M_S = math.sqrt(2 * GRAVITY_M_S2 * COLUMN_HEIGHT_M)
RITTER_FRONT_M_S = 2 * math.sqrt(GRAVITY_M_S2 * COLUMN_HEIGHT_M)


def history(path, reference):
    """(end times of the steps, step sizes, largest speed after each step) of one run."""
    names = ("t_s", "dt_s", "vmax_m_s") if reference else ("time_s", "dt_s", "max_speed_m_s")
    columns = read_columns(path, names)
    if not columns[names[0]]:
        sys.exit(f"speed_history.py: {path} has no steps")
    return [columns[name] for name in names]


def summary_row(name, source, times, dts, speeds):
    """The table row: steps, peak and its time, time-mean, steps above the two physical speeds."""
    peak = max(range(len(speeds)), key=lambda k: speeds[k])
    mean = sum(v * dt for v, dt in zip(speeds, dts)) / sum(dts)
    above_fall = sum(1 for v in speeds if v > FREE_FALL_M_S)
    above_front = sum(1 for v in speeds if v > RITTER_FRONT_M_S)
    return (f"| {name} | {source} | {times[-1]:.3f} | {len(speeds)} | {speeds[peak]:.2f} at {times[peak]:.3f} s "
            f"| {mean:.2f} | {above_fall} | {above_front} |")


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out_prefix, runs, reference = argv[1], [], False
    for arg in argv[2:]:
        if arg == "--reference":
            reference = True
            continue
        name, _, path = arg.partition("=")
        if not path:
            sys.exit(f"speed_history.py: expected NAME=CSV, got {arg!r}")
        runs.append((name, path, reference))
    figure, axes = plt.subplots(figsize=(8, 4.5))
    rows = []
    for name, path, is_reference in runs:
        times, dts, speeds = history(path, is_reference)
        label = f"{name} (reference, measured separately)" if is_reference else name
        axes.plot(times, speeds, "--" if is_reference else "-", linewidth=1, label=label)
        source = "SPlisHSPlasH 2.16, measured separately" if is_reference else "this code"
        rows.append(summary_row(name, source, times, dts, speeds))
    axes.axhline(FREE_FALL_M_S, color="grey", linestyle=":", linewidth=1)
    axes.axhline(RITTER_FRONT_M_S, color="black", linestyle=":", linewidth=1)
    on_right = axes.get_yaxis_transform()  # x in axes fractions, y in data
    axes.text(0.99, FREE_FALL_M_S, "free fall from H: sqrt(2 g H) = %.2f m/s" % FREE_FALL_M_S,
              transform=on_right, ha="right", va="bottom", fontsize=8)
    axes.text(0.99, RITTER_FRONT_M_S, "Ritter's front: 2 sqrt(g H) = %.2f m/s" % RITTER_FRONT_M_S,
              transform=on_right, ha="right", va="bottom", fontsize=8)
    axes.set_xlabel("simulated time (s)")
    axes.set_ylabel("largest particle speed (m/s)")
    axes.set_title("Bench dam break (H = 1 m; our runs at the particle volume 0.8 (2r)^3 unless named):\nlargest speed per step", fontsize=10)
    axes.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)
    save(figure, out_prefix + ".png")
    table = ["| run | code | simulated s | steps | peak max speed (m/s) | time-mean of the max speed (m/s) "
             f"| steps above {FREE_FALL_M_S:.2f} m/s | steps above {RITTER_FRONT_M_S:.2f} m/s |",
             "|---|---|---|---|---|---|---|---|"] + rows
    with open(out_prefix + ".md", "w") as handle:
        handle.write("\n".join(table) + "\n")
    print("wrote %s.md" % out_prefix)


if __name__ == "__main__":
    main(sys.argv)
