#!/usr/bin/env bash
# Scaling plot from the CSV rows of benchmarks/scaling.sh: wall time per
# Newton iteration against DoFs, log-log, one line per (solver, MPI ranks).
# Failed rows are left out. Needs gnuplot (Debian package gnuplot-nox,
# installed with apt-get if missing).
#   benchmarks/plot_scaling.sh rows.csv out.png
set -euo pipefail
csv=$1
png=$2
if ! command -v gnuplot > /dev/null; then
  sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y gnuplot-nox
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Columns 1-13 hold no quoted commas: solver, np, ..., dofs (4), newton (6),
# wall time (12).
tail -n +2 "$csv" | awk -F, '$4 != "" && $6 > 0 {print $1 "," $2}' | sort -u > "$work/pairs"
plot=""
i=0
while IFS=, read -r solver np; do
  i=$((i + 1))
  awk -F, -v s="$solver" -v n="$np" '$1 == s && $2 == n && $4 != "" && $6 > 0 {print $4, $12 / $6}' "$csv" |
    sort -g > "$work/$i.dat"
  plot+="${plot:+, }'$work/$i.dat' using 1:2 with linespoints lw 2 pt 7 title '$solver, np $np'"
done < "$work/pairs"
[ -n "$plot" ] || { echo "no successful rows in $csv" >&2; exit 1; }
gnuplot <<GNUPLOT
set terminal png size 900,600 noenhanced
set output '$png'
set title 'Land 2015 Problem 2: time per Newton iteration'
set logscale xy
set xlabel 'DoFs'
set ylabel 'wall time / Newton iterations [s]'
set grid
set key top left Left reverse
plot $plot
GNUPLOT
