#!/usr/bin/env bash
# pipelines/tbc fem-compare, reduced (issue 18): two configurations (elastic, plane stress and plane
# strain) of a 2000-disc cell against a coarse FEM (1 um elements, run here, about 10 s), gathered by
# post fem-table. Checks that the table holds every configuration and cycle point, that its ratios
# are the per-run reports' differences over the stated scale, and the physics where this size
# resolves it: the top-coat probes P5, P6 within 5 % of the FEM scale at A (measured at 2000 discs,
# graded or uniform: 3.7 % at most). The oxide and bond-coat probes miss by 5-30 % at this size and
# against this coarse FEM (itself 18 % off its 0.5 um result at A) and are not bounded here.
#   tbc_fem_table.sh SOURCE_DIR BIN_DIR WORK_DIR
set -euo pipefail
src=$1 bin=$2 work=$3
out=ctest-fem-table
dir="$src/pipelines/tbc/out/$out"
rm -rf "$dir" "$work/fem"
mkdir -p "$(dirname "$dir")" "$work"
make -s -C "$src/pipelines/tbc" fem-compare BIN="$bin" OUT=$out PARTICLES=2000 FEM_CASES="elastic-stress elastic-strain" \
  FEM_OUT="$work/fem" FEM_SIZE=1e-6 HEAT_FRAMES=2 DWELL_FRAMES=1 2> "$dir.log" || { tail -40 "$dir.log"; exit 1; }
t=$dir/report.json
fail() { echo "tbc_fem_table: $*"; exit 1; }
[[ $(jq -r .format "$t") == tbc-fem-table ]] || fail "format"
[[ $(jq -c '[.cases[].name]' "$t") == '["elastic-stress","elastic-strain"]' ]] || fail "cases: $(jq -c '[.cases[].name]' "$t")"
[[ $(jq -c '[.cases[] | [.points[].point]] | unique' "$t") == '[["A","B","C","D"]]' ]] || fail "points"
[[ $(jq .entries "$t") == 8 ]] || fail "entries"
grep -q '^| elastic-strain | strain | false | D |' "$dir/report.md" || fail "report.md lacks the plane-strain D row"
for c in elastic-stress elastic-strain; do
  r=$dir/$c/report.json
  # The ratio of P2 sigma_yy at A is the report's difference over the point's scale.
  jq -e --slurpfile r "$r" --arg c "$c" '
    (.cases[] | select(.name == $c) | .points[] | select(.point == "A")) as $a
    | ($r[0].fem.probes.P2.A.diff.sigma_yy / $r[0].fem.worst.A.fem_scale) as $want
    | ($a.probes.P2.sigma_yy - $want | fabs) < 1e-12 * ($want | fabs) + 1e-15
      and ($a.ratio - $r[0].fem.worst.A.ratio | fabs) < 1e-15' "$t" > /dev/null || fail "$c: ratios differ from $r"
  worst=$(jq --arg c "$c" '[.cases[] | select(.name == $c) | .points[] | select(.point == "A") | .probes
          | to_entries[] | select(.key | IN("P5","P6")) | .value[] | fabs] | max' "$t")
  awk -v w="$worst" 'BEGIN { exit !(w < 0.05) }' || fail "$c: P5, P6 at A miss the FEM by $worst of its scale (bound 0.05)"
  echo "$c: P5, P6 at A within $worst of the FEM scale"
done
rm -rf "$dir" "$dir.log" "$work/fem"
echo "pipelines/tbc fem-compare (2000 discs, elastic, both planes): ok"
