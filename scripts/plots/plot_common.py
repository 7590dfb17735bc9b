"""Shared pieces of the figure scripts in scripts/plots/: the headless matplotlib backend, reading
the CSVs the validation cases write (header line, comma separated) and saving a figure."""
import csv
import os

import matplotlib

matplotlib.use("Agg")  # no display: the figures are files
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

DPI = 150


def read_rows(path):
    """The rows of a CSV with a header line, as dicts of strings."""
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def read_columns(path, names):
    """The named columns of a CSV as lists of floats; ValueError naming the file if one is absent."""
    rows = read_rows(path)
    columns = {}
    for name in names:
        if rows and name not in rows[0]:
            raise ValueError("%s: no column %r (has %s)" % (path, name, ", ".join(rows[0])))
        columns[name] = [float(row[name]) for row in rows]
    return columns


def save(figure, path):
    """Writes the figure as a PNG (creating the directory) and closes it."""
    directory = os.path.dirname(path)
    if directory:
        os.makedirs(directory, exist_ok=True)
    figure.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(figure)
    print("wrote %s" % path)


def write_csv(path, header, rows):
    """Writes rows (sequences) under a header line; None is written as an empty field."""
    directory = os.path.dirname(path)
    if directory:
        os.makedirs(directory, exist_ok=True)
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(header)
        for row in rows:
            writer.writerow(["" if value is None else value for value in row])
    print("wrote %s" % path)
