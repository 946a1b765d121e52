#!/usr/bin/env bash
# Work-precision diagram from the CSV rows of land2015_refinement.sh: the
# benchmark error (largest deviation of the reported points from the
# reference) against wall time, one line per discretisation. Needs gnuplot
# (Debian package gnuplot-nox).
#   benchmarks/plot_work_precision.sh rows.csv doc/work_precision_problemN.png "title"
set -euo pipefail
csv=$1
png=$2
title=${3:-work-precision}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# One data file per discretisation, ordered by wall time.
tail -n +2 "$csv" | cut -d, -f2 | sort -u > "$work/labels"
plot=""
i=0
while IFS= read -r label; do
  i=$((i + 1))
  awk -F, -v l="$label" '$2 == l {print $5, ($7 > 0 ? $7 : 1e-6)}' "$csv" | sort -g > "$work/$i.dat"
  plot+="${plot:+, }'$work/$i.dat' using 1:2 with linespoints lw 2 pt 7 title '$label'"
done < "$work/labels"
gnuplot <<GNUPLOT
set terminal png size 900,600 noenhanced
set output '$png'
set title '$title'
set logscale xy
set xlabel 'wall time [s] (2 cores)'
set ylabel 'max |z - z_ref| [mm]'
set grid
set key top right
plot $plot
GNUPLOT
