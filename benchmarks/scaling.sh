#!/usr/bin/env bash
# Scaling study on Land et al. 2015 Problem 2 (passive inflation of the
# truncated ellipsoid, 10 load steps): runs it on a series of meshes with each
# linear solver on 1 and 2 MPI ranks and prints a Markdown table of size,
# peak memory, iterations, time per Newton iteration (assembly / factorisation
# or preconditioner set-up / solve), wall time and apex_endo z, each row with
# the command that reproduces it. Then runs two other scenes once (np = 1).
# With a second argument, also writes the rows as CSV (for
# scripts/plot_statistics.py, doc/performance.md); max_rows runs only the first max_rows rows, or
# rows FIRST to LAST (from 1) when given as FIRST-LAST (testing).
#   benchmarks/scaling.sh [build/sarcomere] [rows.csv] [max_rows|FIRST-LAST]
# SCENES="..." replaces the scenes of the second table (empty: none).
set -euo pipefail
exe=$(realpath "${1:-build/sarcomere}")
csv=${2:+$(realpath -m "$2")}
max_rows=${3:-}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
shown_exe=$(realpath --relative-to="$root" "$exe")
scene=prm/land2015_problem2.prm
read -r -a scenes <<< "${SCENES-prm/beam_twitch.prm prm/land2015_problem3.prm}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mumps="Linear solver/Type=direct;Linear solver/Direct solver=MUMPS"
umfpack="Linear solver/Type=direct;Linear solver/Direct solver=UMFPACK"
iterative="Linear solver/Type=iterative"
# Mesh (transmural cells n, surface refinements r): 5 4^r n cells; the
# surface disk has V = 5 4^r + 2^(r+1) + 1 vertices, E = 10 4^r + 2^(r+1)
# edges and F = 5 4^r faces, so Q2/Q1 has 3 (V + E + F)(2n + 1) + V (n + 1)
# DoFs.
m11="Mesh/Ellipsoid transmural cells=1;Mesh/Ellipsoid surface refinements=1"  # 20 cells, 851 DoFs
m32="Mesh/Ellipsoid transmural cells=3;Mesh/Ellipsoid surface refinements=2"  # 240 cells, 7,433 DoFs
m33="Mesh/Ellipsoid transmural cells=3;Mesh/Ellipsoid surface refinements=3"  # 960 cells, 28,921 DoFs
m63="Mesh/Ellipsoid transmural cells=6;Mesh/Ellipsoid surface refinements=3"  # 1,920 cells, 53,566 DoFs
m123="Mesh/Ellipsoid transmural cells=12;Mesh/Ellipsoid surface refinements=3" # 3,840 cells, 102,856 DoFs
m124="Mesh/Ellipsoid transmural cells=12;Mesh/Ellipsoid surface refinements=4" # 15,360 cells, 405,944 DoFs
m85="Mesh/Ellipsoid transmural cells=8;Mesh/Ellipsoid surface refinements=5"   # 40,960 cells, 1,097,724 DoFs
# The first load step only (its Newton iterations give the cost per
# iteration; a failed solve ends the run instead of halving the step).
first="Time/End time=0.1;Time/Maximum step cuts=0"
# The two largest meshes: Newton to 1e-4 of the first residual (fewer
# iterations of the same cost).
firstq="$first;Nonlinear solver/Relative tolerance=1e-4"
# label | solver settings | mesh settings | np (settings separated by ';')
runs=(
  "MUMPS (1,1)|$mumps|$m11|1"
  "MUMPS (1,1)|$mumps|$m11|2"
  "UMFPACK (1,1)|$umfpack|$m11|1"
  "FGMRES+AMG (1,1)|$iterative|$m11|1"
  "FGMRES+AMG (1,1)|$iterative|$m11|2"
  "MUMPS (3,2)|$mumps|$m32|1"
  "MUMPS (3,2)|$mumps|$m32|2"
  "UMFPACK (3,2)|$umfpack|$m32|1"
  "FGMRES+AMG (3,2), first step|$iterative;$first|$m32|1"
  "FGMRES+AMG (3,2), first step|$iterative;$first|$m32|2"
  "MUMPS (3,3)|$mumps|$m33|1"
  "MUMPS (3,3)|$mumps|$m33|2"
  "UMFPACK (3,3)|$umfpack|$m33|1"
  "FGMRES+AMG (3,3), first step|$iterative;$first|$m33|1"
  "MUMPS (6,3), first step|$mumps;$first|$m63|1"
  "MUMPS (6,3), first step|$mumps;$first|$m63|2"
  "FGMRES+AMG (6,3), first step|$iterative;$first|$m63|1"
  "MUMPS (12,3), first step|$mumps;$first|$m123|1"
  "FGMRES+AMG (12,3), first step|$iterative;$first|$m123|1"
  "FGMRES+AMG (12,3), first step|$iterative;$first|$m123|2"
  "FGMRES+AMG (12,4), first step to 1e-4|$iterative;$firstq|$m124|1"
  "FGMRES+AMG (12,4), first step to 1e-4|$iterative;$firstq|$m124|2"
  "FGMRES+AMG (8,5), first step to 1e-4|$iterative;$firstq|$m85|2"
  "FGMRES+AMG (8,5), first step to 1e-4|$iterative;$firstq|$m85|1"
)
if [[ $max_rows == *-* ]]; then
  runs=("${runs[@]:$((${max_rows%-*} - 1)):$((${max_rows#*-} - ${max_rows%-*} + 1))}")
elif [ -n "$max_rows" ]; then
  runs=("${runs[@]:0:$max_rows}")
fi
[ "$(id -u)" -ne 0 ] || export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

csv_quote() { local s=${1//\"/\"\"}; printf '"%s"' "$s"; }
# The last error message of a failed run ($1: stdout, $2: stderr).
last_error() {
  local line
  # Ranks may interleave their messages: keep rank 0's from its start.
  line=$(grep -h 'sarcomere: error:' "$2" "$1" | tail -n 1 | sed 's/.*sarcomere: error:/sarcomere: error:/' || true)
  [ -n "$line" ] || line=$(grep -hi 'error' "$2" "$1" | tail -n 1 || true)
  [ -n "$line" ] || line=$(cat "$2" "$1" | grep -v '^[[:space:]]*$' | tail -n 1 || true)
  printf '%s' "${line//|/\\|}"
}
# Runs "$@" with np ranks ($np), output into $work/$n.{out,err,mem}; sets rc.
# Peak memory is GNU time's %M: for mpirun, the largest resident set of
# mpirun and its descendants (i.e. of one rank), not their sum.
run() {
  local launch=()
  [ "$np" -eq 1 ] || launch=(mpirun -np "$np" --oversubscribe)
  rc=0
  /usr/bin/time -f "%M" -o "$work/$n.mem" "${launch[@]}" "$exe" "$@" \
    > "$work/$n.out" 2> "$work/$n.err" || rc=$?
}
common=(--set "Output/Write VTU=false" --set "Output/Print timing=true")
common_shown=' --set "Output/Write VTU=false" --set "Output/Print timing=true"'

echo "| label | np | cells | DoFs | peak memory [MB] | Newton iterations | Jacobian updates | linear iterations | time per Newton iteration [s]: assembly / set-up / solve | wall time [s] | apex_endo z [mm] | command |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
[ -z "$csv" ] || echo "solver,np,cells,dofs,memory_mb,newton_iterations,jacobian_updates,linear_iterations,assembly_per_newton,setup_per_newton,solve_per_newton,wall_time,apex_endo_z,label,command,error" > "$csv"
n=0
for entry in "${runs[@]}"; do
  n=$((n + 1))
  IFS='|' read -r label solver_settings mesh_settings np <<< "$entry"
  IFS=';' read -r -a settings <<< "$solver_settings;$mesh_settings"
  args=(--set "Output/Directory=$work/run$n" "${common[@]}")
  shown="$common_shown"
  for setting in "${settings[@]}"; do
    args+=(--set "$setting")
    shown+=" --set \"$setting\""
  done
  command="$shown_exe $scene$shown"
  [ "$np" -eq 1 ] || command="mpirun -np $np --oversubscribe $command"
  if [[ $solver_settings =~ Direct\ solver=([A-Z]+) ]]; then solver=${BASH_REMATCH[1]}; else solver=FGMRES+AMG; fi
  echo "[$n/${#runs[@]}] $label, np $np" >&2
  run "$scene" "${args[@]}"
  out=$work/$n.out
  if [ "$rc" -ne 0 ]; then
    error="failed (exit $rc): $(last_error "$out" "$work/$n.err")"
    echo "| $label | $np | $error | | | | | | | | | \`$command\` |"
    [ -z "$csv" ] || echo "$solver,$np,,,,,,,,,,,,$(csv_quote "$label"),$(csv_quote "$command"),$(csv_quote "$error")" >> "$csv"
    continue
  fi
  cells=$(sed -n '1s/.*, \([0-9]*\) cells, \([0-9]*\) DoFs.*/\1/p' "$out")
  dofs=$(sed -n '1s/.*, \([0-9]*\) cells, \([0-9]*\) DoFs.*/\2/p' "$out")
  newton=$(sed -n 's/^summary: .* \([0-9]*\) Newton iterations/\1/p' "$out")
  wall=$(sed -n 's/^  wall time \(.*\) s$/\1/p' "$out")
  z=$(awk '$1 == "point" && $2 == "apex_endo:" {print $5}' "$out")
  memory=$(awk 'END {printf "%.0f", $1 / 1024}' "$work/$n.mem")
  # Linear iterations from the step lines; the rest from the TimerOutput table.
  read -r linear jacobian assembly setup solve < <(awk -F'|' -v n="$newton" '
    $0 ~ /^step +[0-9]+ / {
      m = split($0, w, " ")
      for (i = 1; i < m; ++i) if (w[i] == "linear") { lin += w[i + 1]; iterative = 1 }
    }
    NF == 6 {
      s = $2; gsub(/^ +| +$/, "", s); t = $4; gsub(/[ s]/, "", t)
      if (s == "Assemble Jacobian") jac = $3 + 0
      if (s ~ /^Assemble /) a += t
      else if (s ~ /^Factorise |^Build preconditioner /) p += t
      else if (s ~ /^Solve /) q += t
    }
    END {
      if (n == 0) n = 1
      printf "%s %d %.3g %.3g %.3g\n", (iterative ? lin : "-"), jac, a / n, p / n, q / n
    }' "$out")
  echo "| $label | $np | $cells | $dofs | $memory | $newton | $jacobian | $linear | $assembly / $setup / $solve | $wall | $z | \`$command\` |"
  [ "$linear" != "-" ] || linear=""
  [ -z "$csv" ] || echo "$solver,$np,$cells,$dofs,$memory,$newton,$jacobian,$linear,$assembly,$setup,$solve,$wall,$z,$(csv_quote "$label"),$(csv_quote "$command")," >> "$csv"
done

[ "${#scenes[@]}" -gt 0 ] || exit 0
echo
echo "| scene | DoFs | steps | Newton iterations | wall time [s] | command |"
echo "|---|---|---|---|---|---|"
np=1
for s in "${scenes[@]}"; do
  n=$((n + 1))
  command="$shown_exe $s$common_shown"
  echo "[scene] $s" >&2
  run "$s" --set "Output/Directory=$work/run$n" "${common[@]}"
  out=$work/$n.out
  if [ "$rc" -ne 0 ]; then
    echo "| $s | failed (exit $rc): $(last_error "$out" "$work/$n.err") | | | | \`$command\` |"
    continue
  fi
  dofs=$(sed -n '1s/.*, \([0-9]*\) DoFs.*/\1/p' "$out")
  steps=$(sed -n 's/^summary: \([0-9]*\) steps, \([0-9]*\) Newton iterations/\1/p' "$out")
  newton=$(sed -n 's/^summary: \([0-9]*\) steps, \([0-9]*\) Newton iterations/\2/p' "$out")
  wall=$(sed -n 's/^  wall time \(.*\) s$/\1/p' "$out")
  echo "| $s | $dofs | $steps | $newton | $wall | \`$command\` |"
done
