#!/usr/bin/env bash
# Refinement study of a Land et al. 2015 problem: runs the scene on a series
# of meshes and element types and prints a Markdown table of cells, DoFs,
# wall time, Newton iterations and the reported point coordinate, each row
# with the command that reproduces it.
#   benchmarks/land2015_refinement.sh problem1 [build/sarcomere]
set -euo pipefail
problem=${1:-problem1}
exe=${2:-build/sarcomere}
scene=prm/land2015_${problem}.prm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

case $problem in
  problem1)
    column="tip z [mm]"
    point="tip"
    runs=(
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=10, 1, 1"
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=20, 2, 2"
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=40, 4, 4"
      "Q2/Q1 hex|Mesh/Type=box|Mesh/Subdivisions=60, 6, 6"
      "P2/P1 tet|Mesh/Type=box tetrahedra|Mesh/Subdivisions=10, 1, 1"
      "P2/P1 tet|Mesh/Type=box tetrahedra|Mesh/Subdivisions=20, 2, 2"
      "P2/P1 tet|Mesh/Type=box tetrahedra|Mesh/Subdivisions=40, 4, 4"
      "Q1 hex, penalty|Mesh/Type=box|Mesh/Subdivisions=40, 4, 4|Finite element/Polynomial degree=1|Materials/Incompressibility=penalty|Materials/Bulk modulus=1000"
    )
    ;;
  *)
    echo "unknown problem '$problem'" >&2
    exit 2
    ;;
esac

echo "| discretisation | cells | DoFs | wall time [s] | Newton iterations | $column | command |"
echo "|---|---|---|---|---|---|---|"
for run in "${runs[@]}"; do
  IFS='|' read -r -a fields <<< "$run"
  label=${fields[0]}
  args=(--set "Output/Directory=$work/out" --set "Output/Write VTU=false")
  shown=""
  for setting in "${fields[@]:1}"; do
    args+=(--set "$setting")
    shown+=" --set \"$setting\""
  done
  log=$("$exe" "$scene" "${args[@]}" 2>&1)
  cells=$(sed -n 's/.*, \([0-9]*\) cells, \([0-9]*\) DoFs.*/\1/p' <<< "$log")
  dofs=$(sed -n 's/.*, \([0-9]*\) cells, \([0-9]*\) DoFs.*/\2/p' <<< "$log")
  newton=$(sed -n 's/^summary: .* \([0-9]*\) Newton iterations/\1/p' <<< "$log")
  wall=$(sed -n 's/^  wall time \(.*\) s$/\1/p' <<< "$log")
  z=$(awk -v p="$point" '$1 == "point" && $2 == p":" {print $5}' <<< "$log")
  echo "| $label | $cells | $dofs | $wall | $newton | $z | \`$exe $scene$shown\` |"
done
