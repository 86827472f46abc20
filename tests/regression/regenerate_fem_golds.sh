#!/usr/bin/env bash
# Regenerate the FEM regression golds (tests/regression/cases/fem-*/gold.txt and
# gold-tractions.csv) from the current build: run this only after a change to the FEM that
# is meant to change its numbers, say why in the commit, and check the new numbers against
# the verification tests first (they are what makes the golds believable).
#   usage: tests/regression/regenerate_fem_golds.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
for dir in tests/regression/cases/fem-*/; do
  dir=${dir%/}
  out=$(mktemp -d)/run
  "$build/stripcheck" solve "$dir/scene.prm" --solver fem --out "$out" > /dev/null
  python3 - "$dir" "$out" "$commit" <<'PY'
import json, sys
d, out, commit = sys.argv[1:4]
s = json.load(open(out + '/summary.json'))
keys = [('a_over_aH_raw', 'the FE\'s own edge'), ('pmax_over_pH_raw', 'nodal peak'),
        ('e_over_a_raw', 'eccentricity (0 in the half model)'), ('a_over_aH', 'extrapolated (error-bar levels)'),
        ('a_over_aH_error', 'its error bar'), ('normal_load', 'the BEM load at S = 20 for the scene\'s b/a')]
lines = [
 '# source: regenerate_fem_golds.sh at commit %s: stripcheck solve scene.prm --solver fem (N = 8, k = 2).' % commit,
 '# why believed: the same FEM passes the patch test, Hertz and Cattaneo-Mindlin limits, the Coulomb',
 '#   bound and traction equilibrium on every step, and agrees with the BEM within error bars on every',
 '#   example scene (fem, verification and regression labels); this gold guards against unintended change.',
 '# tolerances: the same inputs through the same direct solver: only round-off and the active-set',
 '#   iteration order may differ (abs 1e-9, rel 1e-7); error bars are differences of extrapolations',
 '#   that amplify round-off (rel 1e-5).',
 'solver fem',
 '# key            value             abs_tol  rel_tol']
for k, why in keys:
    rel = '1e-5' if k.endswith('_error') else '1e-7'
    lines.append('%-18s %-20.12g 1e-9     %s     # %s' % (k, s[k], rel, why))
for i, (x1, x2) in enumerate(s['stick_zones']):
    lines.append('stick_zone %d %.12g %.12g 1e-7   # boundary positions, x/a' % (i, x1, x2))
lines.append('tractions 1e-9 1e-7   # every numeric column of gold-tractions.csv (p, q, u_rel)')
open(d + '/gold.txt', 'w').write('\n'.join(lines) + '\n')
PY
  cp "$out/tractions.csv" "$dir/gold-tractions.csv"
  echo "regenerated $dir"
done
