#!/usr/bin/python3
"""Plot columns of statistics.csv files (or any CSV table) as a PNG.

Each panel draws columns against an x column (default: time); several CSV
files are overlaid in every panel, for comparing runs.

    scripts/plot_statistics.py RUN/statistics.csv --list
    scripts/plot_statistics.py RUN/statistics.csv out.png \\
        --columns lv_pressure,lv_volume            # one panel per column
    scripts/plot_statistics.py RUN/statistics.csv pv.png --x lv_volume \\
        --y lv_pressure --scale lv_pressure=mmHg,lv_volume=mL   # PV loop
    scripts/plot_statistics.py A/statistics.csv B/statistics.csv out.png \\
        --columns mean_active_stress --labels A,B  # two runs compared

Panels, in command-line order:
  --columns C1,C2  one panel per column, against --x;
  --y C1,C2        one panel with these columns together; "X:C1,C2" gives
                   the panel its own x column (--y lv_volume:lv_pressure).
A column may be a ratio of two columns, "A/B" (wall_time/newton_iterations).
With no panel option, every numeric column gets a panel.

Units: a file NAME.csv may have a side file NAME_columns.csv (header
column,unit,description; the solver writes statistics_columns.csv). Axis
labels read "column [unit]" from it, or the bare column name without it.
--scale COL=UNIT converts a column (SI units are assumed when the side file
is absent): pressures to mmHg or kPa, volumes to mL, flows to mL/s, lengths
to mm, times to ms.

Tables of runs (the CSV rows of the benchmark scripts): --group COL[,COL]
draws one line per distinct value, with markers, sorted by x; --log x|y|xy.
Rows with an empty or non-numeric entry in a plotted column are left out.

Needs matplotlib and numpy (Debian packages python3-matplotlib,
python3-numpy) for Debian's /usr/bin/python3, which the first line names.
"""
import argparse
import csv
import math
import os
import sys

# Each unit: (dimension, value in SI units).
UNITS = {
    "Pa": ("pressure", 1.0),
    "kPa": ("pressure", 1e3),
    "mmHg": ("pressure", 133.322387415),
    "m": ("length", 1.0),
    "mm": ("length", 1e-3),
    "m^3": ("volume", 1.0),
    "mm^3": ("volume", 1e-9),
    "mL": ("volume", 1e-6),
    "L": ("volume", 1e-3),
    "m^3/s": ("flow", 1.0),
    "mm^3/s": ("flow", 1e-9),
    "mL/s": ("flow", 1e-6),
    "L/min": ("flow", 1e-3 / 60),
    "s": ("time", 1.0),
    "ms": ("time", 1e-3),
    "J": ("energy", 1.0),
    "mJ": ("energy", 1e-3),
    "W": ("power", 1.0),
    "mW": ("power", 1e-3),
}
SI = {"pressure": "Pa", "length": "m", "volume": "m^3", "flow": "m^3/s",
      "time": "s", "energy": "J", "power": "W"}


def fail(message):
    sys.exit(f"plot_statistics.py: {message}")


class Table:
    """The columns of one CSV file, with units from its side file."""

    def __init__(self, path, label):
        self.path = path
        self.label = label
        try:
            with open(path, newline="") as f:
                rows = [r for r in csv.reader(
                    line for line in f if not line.startswith("#")) if r]
        except OSError as e:
            fail(f"cannot read {path}: {e.strerror}")
        if not rows:
            fail(f"{path} is empty (no header line)")
        self.names = [n.strip() for n in rows[0]]
        self.values = {n: [] for n in self.names}
        for number, row in enumerate(rows[1:], start=2):
            if len(row) != len(self.names):
                fail(f"{path}, line {number}: {len(row)} entries, "
                     f"the header names {len(self.names)}")
            for name, entry in zip(self.names, row):
                self.values[name].append(entry.strip())
        self.units, self.descriptions = {}, {}
        side = os.path.splitext(path)[0] + "_columns.csv"
        if os.path.exists(side):
            with open(side, newline="") as f:
                for r in csv.DictReader(f):
                    if "column" not in r or "unit" not in r:
                        fail(f"{side}: the header must be "
                             "column,unit,description")
                    self.units[r["column"]] = (r["unit"] or "").strip()
                    self.descriptions[r["column"]] = (
                        r.get("description") or "").strip()

    def numeric(self, name):
        out = []
        for entry in self.values[name]:
            try:
                out.append(float(entry))
            except ValueError:
                out.append(math.nan)
        return out

    def is_numeric(self, name):
        return any(not math.isnan(v) for v in self.numeric(name))

    def check(self, name):
        for part in name.split("/"):
            if part not in self.values:
                fail(f"{self.path} has no column '{part}' "
                     f"(its columns: {', '.join(self.names)})")


def parse_scales(options):
    scales = {}
    for option in options:
        for item in option.split(","):
            column, sep, unit = item.partition("=")
            if not sep or unit not in UNITS:
                fail(f"--scale '{item}': expected COLUMN=UNIT with UNIT one "
                     f"of {', '.join(UNITS)}")
            scales[column.strip()] = unit
    return scales


def series(table, name, scales):
    """Values and unit of a column (or a ratio A/B) after --scale."""
    parts = name.split("/")
    if len(parts) == 2:
        (a, ua), (b, ub) = (series(table, p, scales) for p in parts)
        unit = (f"{ua}/{ub}" if ua and ub else ua or (f"1/{ub}" if ub else ""))
        return [x / y if y else math.nan for x, y in zip(a, b)], unit
    values = table.numeric(name)
    unit = table.units.get(name, "")
    if name in scales:
        target = scales[name]
        dimension, to_si = UNITS[target]
        source = unit or SI[dimension]
        if source not in UNITS or UNITS[source][0] != dimension:
            fail(f"--scale {name}={target}: the column's unit is "
                 f"'{source}' ({table.path}), not a {dimension}")
        factor = UNITS[source][1] / to_si
        values = [v * factor for v in values]
        unit = target
    return values, unit


def axis_label(name, unit):
    return f"{name} [{unit}]" if unit and unit != "1" else name


def parse_panels(args, tables):
    """[(x column, [y columns])] in command-line order."""
    panels = []
    for kind, spec in args.panels:
        x, sep, ys = spec.rpartition(":") if kind == "y" else ("", "", spec)
        x = x if sep else args.x
        columns = [c.strip() for c in ys.split(",") if c.strip()]
        if not columns:
            fail(f"--{kind} '{spec}' names no column")
        if kind == "y":
            panels.append((x, columns))
        else:
            panels.extend((x, [c]) for c in columns)
    if not panels:
        first = tables[0]
        panels = [(args.x, [n]) for n in first.names
                  if n != args.x and first.is_numeric(n)]
    for x, columns in panels:
        for table in tables:
            for c in [x] + columns:
                table.check(c)
    return panels


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        epilog="\n".join(__doc__.splitlines()[2:]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("files", nargs="+", metavar="FILE",
                        help="CSV files, then the PNG to write (no PNG "
                             "with --list)")
    parser.add_argument("--list", action="store_true",
                        help="list the columns of each CSV file and exit")
    parser.add_argument("--x", default="time",
                        help="x column of the panels (default: time)")
    parser.add_argument("--columns", action="append", default=[],
                        type=lambda s: ("columns", s),
                        dest="panels", help="C1,C2: one panel per column")
    parser.add_argument("--y", action="append", type=lambda s: ("y", s),
                        dest="panels",
                        help="[X:]C1,C2: one panel with these columns")
    parser.add_argument("--scale", action="append", default=[],
                        help="COLUMN=UNIT[,COLUMN=UNIT]: convert a column")
    parser.add_argument("--period", type=float, default=None,
                        help="split curves whose x is not the time into "
                             "one per period of the time column [s] "
                             "(heartbeats)")
    parser.add_argument("--group", default=None,
                        help="C1[,C2]: one line per distinct value of these "
                             "columns, points sorted by x")
    parser.add_argument("--log", choices=["x", "y", "xy"], default=None)
    parser.add_argument("--labels", default=None,
                        help="L1,L2: legend names of the CSV files "
                             "(default: their folders)")
    parser.add_argument("--title", default=None)
    parser.add_argument("--xlabel", default=None)
    parser.add_argument("--ylabel", default=None)
    parser.add_argument("--size", default="6.4x4.6",
                        help="WxH of one panel in inches (default 6.4x4.6)")
    args = parser.parse_args()

    if args.list:
        for path in args.files:
            table = Table(path, path)
            print(f"{path}:")
            for name in table.names:
                unit = table.units.get(name, "")
                text = table.descriptions.get(name, "")
                print(f"  {axis_label(name, unit)}" + (f": {text}" if text
                                                       else ""))
        return
    if len(args.files) < 2 or not args.files[-1].endswith(".png"):
        fail("give the CSV files, then the PNG to write (FILE.png)")
    png, paths = args.files[-1], args.files[:-1]
    labels = args.labels.split(",") if args.labels else [
        os.path.basename(os.path.dirname(os.path.abspath(p))) for p in paths]
    if len(labels) != len(paths):
        fail(f"--labels names {len(labels)} files, {len(paths)} are given")
    tables = [Table(p, l) for p, l in zip(paths, labels)]
    scales = parse_scales(args.scale)
    args.panels = args.panels or []
    panels = parse_panels(args, tables)
    groups = args.group.split(",") if args.group else []
    for table in tables:
        for g in groups:
            table.check(g)
        if args.period:
            table.check("time")
    try:
        width, height = (float(v) for v in args.size.split("x"))
    except ValueError:
        fail(f"--size '{args.size}': expected WxH in inches, e.g. 6.4x4.6")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail("matplotlib is missing: apt-get install python3-matplotlib")

    n = len(panels)
    ncols = 1 if n == 1 else 2 if n in (2, 4) else 3
    nrows = (n + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, squeeze=False,
                             figsize=(width * ncols, height * nrows))
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax, (x, columns) in zip(axes.flat, panels):
        draw_panel(ax, x, columns, tables, scales, groups, args)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    try:
        fig.savefig(png, dpi=100)
    except OSError as e:
        fail(f"cannot write {png}: {e.strerror}")


def draw_panel(ax, x, columns, tables, scales, groups, args):
    y_units = set()
    n_curves = 0
    for table in tables:
        xs, x_unit = series(table, x, scales)
        for column in columns:
            ys, y_unit = series(table, column, scales)
            y_units.add(y_unit)
            name = []
            if len(tables) > 1:
                name.append(table.label)
            if len(columns) > 1:
                name.append(column)
            for key, rows in split(table, groups, x, args.period):
                points = [(xs[i], ys[i]) for i in rows
                          if not math.isnan(xs[i]) and not math.isnan(ys[i])]
                if groups:
                    points.sort()
                if not points:
                    continue
                ax.plot([p[0] for p in points], [p[1] for p in points],
                        marker="o" if groups else None, ms=4,
                        label=", ".join(name + key) or None)
                n_curves += 1
    ax.set_xlabel(args.xlabel or axis_label(x, x_unit))
    unit = y_units.pop() if len(y_units) == 1 else ""
    ax.set_ylabel(args.ylabel or axis_label(", ".join(columns), unit))
    if args.log:
        if "x" in args.log:
            ax.set_xscale("log")
        if "y" in args.log:
            ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both" if args.log else "major")
    if n_curves > 1:
        ax.legend(fontsize="small")


def split(table, groups, x, period):
    """(legend entries, row indices) of each curve of a table."""
    n = len(table.values[table.names[0]])
    if groups:
        keys = {}
        numbers = {g: table.numeric(g) for g in groups}
        for i in range(n):
            # Numbers are named ("np 2"), words stand alone ("MUMPS").
            key = tuple(table.values[g][i] if math.isnan(numbers[g][i])
                        else f"{g} {table.values[g][i]}" for g in groups)
            keys.setdefault(key, []).append(i)
        return [(list(k), rows) for k, rows in sorted(keys.items())]
    if period and x != "time":
        beats = {}
        for i, t in enumerate(table.numeric("time")):
            if not math.isnan(t):
                beats.setdefault(int((t - 1e-9) // period), []).append(i)
        return [([f"beat {b + 1}"], rows) for b, rows in sorted(beats.items())]
    return [([], list(range(n)))]


if __name__ == "__main__":
    main()
