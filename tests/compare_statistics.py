#!/usr/bin/env python3
"""Compares the physical columns of a run's statistics.csv with the expected
ones of a scene test (tests/scene_test.cmake), or writes them.

  compare_statistics.py RUN/statistics.csv tests/NAME.output
  compare_statistics.py RUN/statistics.csv --write tests/NAME.output

The expected file is statistics.csv without the solver's own columns (Newton
and linear iterations, Jacobian updates, residuals: the test
newton_quadratic_convergence checks those), as the run wrote it. The rows and
column names must be the same, and every value must agree:
  |value - expected| <= relative |expected| + absolute scale,
where the scale is the largest expected magnitude of the column, or of all
three coordinates for those of a labelled point (LABEL:x, LABEL:y, LABEL:z):
zeros (the active stress before depolarisation, a coordinate that stays on
the axis up to round-off) are compared at the scale of their quantity. Exits
with 1 and lists the first differences if they do not agree.
"""
import argparse
import csv
import sys

SOLVER_COLUMNS = {"newton_iterations", "jacobian_updates",
                  "linear_iterations", "initial_residual", "final_residual"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"{path}: empty")
    return rows[0], rows[1:]


def physical(header, rows):
    keep = [c for c, name in enumerate(header) if name not in SOLVER_COLUMNS]
    return ([header[c] for c in keep],
            [[row[c] for c in keep] for row in rows])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("statistics", help="statistics.csv of the run")
    parser.add_argument("expected", help="the expected physical columns")
    parser.add_argument("--write", action="store_true",
                        help="write the expected file instead of comparing")
    parser.add_argument("--relative", type=float, default=1e-6)
    parser.add_argument("--absolute", type=float, default=1e-8,
                        help="of the scale of the column")
    args = parser.parse_args()

    header, rows = physical(*read(args.statistics))
    if args.write:
        with open(args.expected, "w", newline="") as f:
            csv.writer(f, lineterminator="\n").writerows([header] + rows)
        return 0

    expected_header, expected_rows = read(args.expected)
    if header != expected_header:
        sys.exit(f"columns {header}\ndiffer from {args.expected}: "
                 f"{expected_header}")
    if len(rows) != len(expected_rows):
        sys.exit(f"{len(rows)} rows, {args.expected} has "
                 f"{len(expected_rows)}")
    values = [[float(v) for v in row] for row in rows]
    expected = [[float(v) for v in row] for row in expected_rows]
    group = [name.rsplit(":", 1)[0] for name in header]
    largest = {}
    for c, g in enumerate(group):
        largest[g] = max([largest.get(g, 0.)] +
                         [abs(row[c]) for row in expected])
    scale = [largest[g] for g in group]
    differences = []
    for r, (row, expected_row) in enumerate(zip(values, expected)):
        for c, (v, e) in enumerate(zip(row, expected_row)):
            if not abs(v - e) <= args.relative * abs(e) + args.absolute * scale[c]:
                differences.append(f"row {r + 1} ({header[0]} {rows[r][0]}), "
                                   f"{header[c]}: {rows[r][c]}, expected "
                                   f"{expected_rows[r][c]}")
    if differences:
        print(f"{len(differences)} values differ from {args.expected} "
              f"(relative {args.relative}, absolute {args.absolute} of the "
              "column's scale):", *differences[:20], sep="\n  ")
        return 1
    print(f"{len(rows)} rows of {len(header)} columns agree with "
          f"{args.expected}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
