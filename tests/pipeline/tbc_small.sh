#!/usr/bin/env bash
# The main job end to end, reduced (issue 7): pipelines/tbc reference-cell with 1500 discs and a
# 10 min dwell, all four effects; checks report.json's keys and that every output file is there.
#   tbc_small.sh SOURCE_DIR BIN_DIR CHECK_REPORT
set -euo pipefail
src=$1 bin=$2 check=$3
out=ctest-small
dir="$src/pipelines/tbc/out/$out"
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"  # out/ is not in a fresh clone (git ignores it)
make -s -C "$src/pipelines/tbc" reference-cell BIN="$bin" OUT=$out PARTICLES=1500 DWELL=600 HEAT_FRAMES=5 \
  DWELL_FRAMES=4 STEP_TOLERANCE=1e-2 PROBE_RADIUS=6e-7 2> "$dir.log" || { tail -40 "$dir.log"; exit 1; }
"$check" "$dir/report.json"
for f in report.md vtk/run.pvd sxx_probes.png sxx_probes_tc.png temperature.png scene.toml run.json \
         sxx_A.png sxx_B.png sxx_C.png sxx_D.png sxx_A_tc.png sxx_B_tc.png sxx_C_tc.png sxx_D_tc.png; do
  [[ -s $dir/$f ]] || { echo "missing output: $dir/$f"; exit 1; }
done
grep -q '^## Probes' "$dir/report.md"
# The shortened cycle: D = 600 + DWELL.
grep -q 'A=300,B=600,C=900,D=1200' "$dir/points"
rm -rf "$dir" "$dir.log"
echo "pipelines/tbc reference-cell (1500 discs, 10 min dwell): ok"
