#!/usr/bin/env bash
# Physical checks of the main job on a reduced cell (issue 7; tests/pipeline/check_physics.cpp):
# pipelines/tbc reference-cell with 1500 discs (3000 and 12000 for the size check), probes averaged
# over 1 um (0.6 um for the size check): at these sizes 0.25 um holds about one disc, and a one-disc
# probe has no scatter to compare with.
#   creep off, 10 min dwell:        every stress back to zero at D
#   creep on (n = 1), 10 h dwell:   probes relaxed at C, residual stress at D (plane stress and plane
#                                   strain); symmetric about x = 6 um within the scatter between seeds
#   all effects, 3000 vs 12000 discs: probe values at A change by less than their scatter
#   tbc_physics.sh SOURCE_DIR BIN_DIR CHECK_PHYSICS
set -euo pipefail
src=$1 bin=$2 check=$3
out="$src/pipelines/tbc/out"
run() {  # run NAME make-variables...
  local name=$1
  shift
  rm -rf "$out/ctest-$name"
  mkdir -p "$out"
  make -s -C "$src/pipelines/tbc" reference-cell BIN="$bin" OUT="ctest-$name" PARTICLES=1500 HEAT_FRAMES=5 \
    DWELL_FRAMES=4 PROBE_RADIUS=1e-6 "$@" 2> "$out/ctest-$name.log" || { tail -40 "$out/ctest-$name.log"; exit 1; }
}
creep=thermal_expansion,temperature_dependent_elasticity,norton_creep
run elastic EFFECTS=thermal_expansion,temperature_dependent_elasticity DWELL=600
"$check" zero-at-D "$out/ctest-elastic/report.json"
for plane in stress strain; do
  run creep-$plane EFFECTS=$creep PLANE=$plane
  "$check" relaxed-at-C "$out/ctest-creep-$plane/report.json"
  "$check" residual-at-D "$out/ctest-creep-$plane/report.json"
done
# Symmetry is judged against the scatter between two packings (seeds 1 and 2) of the same run.
run creep-seed2 EFFECTS=$creep SEED=2
"$check" symmetric "$out/ctest-creep-stress/results.h5" "$out/ctest-creep-seed2/results.h5" "$out/ctest-creep-stress/report.json"
# At 1500 discs the top-coat probe just above the valley's interface is not resolved (P6 sigma_yy
# moved by 1.3 x its scatter against 6000 discs); 3000 against 12000 discs, the disc means over 0.6 um
# (check_physics converged).
run coarse DWELL=600 PARTICLES=3000 PROBE_RADIUS=6e-7
run fine DWELL=600 PARTICLES=12000 PROBE_RADIUS=6e-7
"$check" converged "$out/ctest-coarse/report.json" "$out/ctest-fine/report.json"
for name in elastic creep-stress creep-strain creep-seed2 coarse fine; do rm -rf "$out/ctest-$name" "$out/ctest-$name.log"; done
echo "pipelines/tbc physical checks: ok"
