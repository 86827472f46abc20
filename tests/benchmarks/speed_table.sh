#!/usr/bin/env bash
# The README's speed table (issue 15), regenerated: every regime's scene through both solvers
# at several resolutions, one run each on this machine, with the time (summary.json
# wall_seconds: the solve and its error-bar levels; solver_seconds: the primary solve alone)
# and the solver's own error bars of a/a_H and p_max/p_H; then the FEM's N = 32 Mindlin run
# at mpirun -np 1 and 2. Prints Markdown on stdout; paste it between the README's
# "speed table" markers.
#   tests/benchmarks/speed_table.sh [build-dir]       (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
exe="$build/stripcheck"
out=$(mktemp -d /tmp/stripcheck-speed-XXXXXX)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

field() { # field FILE KEY: a number from summary.json
  sed -n "s/^ *\"$2\": \(-\{0,1\}[0-9.eE+-]*\),\{0,1\}$/\1/p" "$1" | head -1
}
row() { # row SCENE SOLVER PARAMETER VALUE [mpirun prefix]
  local scene=$1 solver=$2 key=$3 value=$4 dir="$out/$1-$2-$4"
  shift 4
  local t0 t1
  t0=$(date +%s.%N)
  "$@" "$exe" solve "compare/scenes/$scene.prm" --solver "$solver" --out "$dir" --set "$key=$value" >/dev/null 2>&1
  t1=$(date +%s.%N)
  local s="$dir/summary.json"
  printf '| %s | %s | %s | %s | %.3g | %.3g | %.7f ± %.1e | %.7f ± %.1e |\n' "$scene" "$solver" \
    "${key##*/} = $value${*:+ ($*)}" "$(field "$s" n_unknowns)" "$(awk "BEGIN {print $t1 - $t0}")" \
    "$(field "$s" wall_seconds)" "$(field "$s" a_over_aH)" "$(field "$s" a_over_aH_error)" \
    "$(field "$s" pmax_over_pH)" "$(field "$s" pmax_over_pH_error)"
}

echo "Measured $(date -u +%Y-%m-%d) on $(nproc) cores ($(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)),"
echo "one run each, by \`tests/benchmarks/speed_table.sh\`. Process: the whole \`stripcheck solve\`"
echo "(start-up, the solve, its error-bar levels, output); wall: summary.json wall_seconds (the"
echo "solve with its error-bar levels). Values: the headline (extrapolated) value ± the solver's own"
echo "error estimate."
echo
echo "| scene | solver | resolution | unknowns | process [s] | wall [s] | a/a_H | p_max/p_H |"
echo "|---|---|---|---|---|---|---|---|"
for scene in default sliding-f03-b05 adhesive-b0343 frictional-f02-b06 mindlin-b1-q05; do
  for S in 20 40 80 160; do row "$scene" bem "bem/elements per half-width" "$S"; done
  for N in 8 16 32; do row "$scene" fem "fem/elements per hertz half-width" "$N"; done
done
echo
echo "The FEM under MPI (the same N = 32 Mindlin run; the results agree to 1e-8, checked by"
echo "\`FemMpi.TwoRanksGiveTheSerialSummaryHeavy\` at the default N):"
echo
echo "| scene | solver | resolution | unknowns | process [s] | wall [s] | a/a_H | p_max/p_H |"
echo "|---|---|---|---|---|---|---|---|"
row mindlin-b1-q05 fem "fem/elements per hertz half-width" 32 mpirun -np 1
row mindlin-b1-q05 fem "fem/elements per hertz half-width" 32 mpirun -np 2
