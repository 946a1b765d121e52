#!/usr/bin/env bash
# Refinement study of a Land et al. 2015 problem: runs the scene on a series
# of meshes and element types and prints a Markdown table of cells, DoFs,
# wall time, Newton iterations, the benchmark's point coordinates and their
# error against the reference, each row with the command that reproduces it.
# With a third argument, also writes the rows as CSV to that file (for
# scripts/plot_statistics.py, doc/verification.md).
#   benchmarks/land2015_refinement.sh problem1|problem2|problem3 [build/sarcomere] [rows.csv]
set -euo pipefail
problem=${1:-problem1}
exe=${2:-build/sarcomere}
csv=${3:-}
scene=prm/land2015_${problem}.prm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

lv_runs=(
  "Q2/Q1 hex|Mesh/Ellipsoid transmural cells=1|Mesh/Ellipsoid surface refinements=1"
  "Q2/Q1 hex|Mesh/Ellipsoid transmural cells=2|Mesh/Ellipsoid surface refinements=2"
  "Q2/Q1 hex|Mesh/Ellipsoid transmural cells=2|Mesh/Ellipsoid surface refinements=3"
  "Q2/Q1 hex|Mesh/Ellipsoid transmural cells=3|Mesh/Ellipsoid surface refinements=3"
  "P2/P1 tet|Mesh/Type=gmsh|Mesh/File name=../meshes/ellipsoid_coarse.msh"
  "Q1 hex, penalty|Mesh/Ellipsoid transmural cells=2|Mesh/Ellipsoid surface refinements=3|Finite element/Polynomial degree=1|Materials/Incompressibility=penalty|Materials/Bulk modulus=1000"
  "Q1 hex, penalty|Mesh/Ellipsoid transmural cells=4|Mesh/Ellipsoid surface refinements=4|Finite element/Polynomial degree=1|Materials/Incompressibility=penalty|Materials/Bulk modulus=1000"
  "P1 tet, penalty|Mesh/Type=gmsh|Mesh/File name=../meshes/ellipsoid_fine.msh|Finite element/Polynomial degree=1|Materials/Incompressibility=penalty|Materials/Bulk modulus=1000"
)
case $problem in
  problem1)
    points=(tip)
    references=(4.17)
    runs=(
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=10, 1, 1"
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=20, 2, 2"
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=40, 4, 4"
      "P2/P1 tet|Mesh/Type=box tetrahedra|Mesh/Subdivisions=10, 1, 1"
      "P2/P1 tet|Mesh/Type=box tetrahedra|Mesh/Subdivisions=20, 2, 2"
      "P2/P1 tet|Mesh/Type=box tetrahedra|Mesh/Subdivisions=40, 4, 4"
      "Q1 hex, penalty|Mesh/Type=box|Mesh/Subdivisions=40, 4, 4|Finite element/Polynomial degree=1|Materials/Incompressibility=penalty|Materials/Bulk modulus=1000"
    )
    ;;
  problem2)
    points=(apex_endo apex_epi)
    references=(-26.61 -28.28)
    runs=("${lv_runs[@]}")
    ;;
  problem3)
    points=(apex_endo apex_epi)
    references=(-12.35 -15.45)
    runs=("${lv_runs[@]}")
    ;;
  *)
    echo "unknown problem '$problem'" >&2
    exit 2
    ;;
esac

header="| discretisation | cells | DoFs | wall time [s] | Newton iterations |"
rule="|---|---|---|---|---|"
for i in "${!points[@]}"; do
  header+=" ${points[$i]} z [mm] (ref. ${references[$i]}) |"
  rule+="---|"
done
echo "$header command |"
echo "$rule---|"
[ -z "$csv" ] || echo "problem,discretisation,cells,dofs,wall_time,newton_iterations,error" > "$csv"
for run in "${runs[@]}"; do
  IFS='|' read -r -a fields <<< "$run"
  label=${fields[0]}
  args=(--set "Output/Directory=$work/out" --set "Output/Write VTU=false")
  shown=""
  for setting in "${fields[@]:1}"; do
    args+=(--set "$setting")
    shown+=" --set \"$setting\""
  done
  if ! log=$("$exe" "$scene" "${args[@]}" 2>&1); then
    echo "| $label | failed: $(tail -n 1 <<< "$log") | | | | \`$exe $scene$shown\` |"
    continue
  fi
  cells=$(sed -n 's/.*, \([0-9]*\) cells, \([0-9]*\) DoFs.*/\1/p' <<< "$log")
  dofs=$(sed -n 's/.*, \([0-9]*\) cells, \([0-9]*\) DoFs.*/\2/p' <<< "$log")
  newton=$(sed -n 's/^summary: .* \([0-9]*\) Newton iterations/\1/p' <<< "$log")
  wall=$(sed -n 's/^  wall time \(.*\) s$/\1/p' <<< "$log")
  row="| $label | $cells | $dofs | $wall | $newton |"
  error=0
  for i in "${!points[@]}"; do
    z=$(awk -v p="${points[$i]}" '$1 == "point" && $2 == p":" {print $5}' <<< "$log")
    row+=" $(printf '%.3f' "$z") |"
    error=$(awk -v z="$z" -v r="${references[$i]}" -v e="$error" 'BEGIN {d = z - r; if (d < 0) d = -d; print (d > e ? d : e)}')
  done
  echo "$row \`$exe $scene$shown\` |"
  [ -z "$csv" ] || echo "$problem,${label//,/},$cells,$dofs,$wall,$newton,$error" >> "$csv"
done
