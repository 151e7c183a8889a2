#!/usr/bin/env bash
# One run of the accuracy study (issue 8): the TBC reference cell of pipelines/tbc over the reference
# thermal cycle, with the study's knobs. The scene is written by pipelines/tbc/make_scene.sh (called,
# not copied) and given the creep integrator; then simulate and post report. Environment:
#   DIR          run folder (created); PACKING  the packing to use (pack --reference-cell)
#   BIN ROOT     the tools and the repository root
#   STEP_TOLERANCE  creep error per step;  INTEGRATOR  rkc | heun;  PROBE_RADIUS [m]
#   EDGE_MARGIN [m]  the fixed margin of the layers' interior means (post report --edge-margin)
#   WINDOWS POINTS   the fixed boxes and cycle points of measure.sh
#   EFFECTS DWELL SEED PARTICLES  as in pipelines/tbc;  KEEP_RESULTS=1 keeps results.h5 (else removed)
# Writes DIR/scene.toml, run.json, simulate.json, report.json, flat.txt (report.json as "key value"
# lines, flatten_json.awk), measures.txt (measure.sh: the probes, windows and means the errors use)
# and one log per stage.
set -euo pipefail
: "${DIR:?}" "${PACKING:?}" "${BIN:?}" "${ROOT:?}" "${STEP_TOLERANCE:?}" "${INTEGRATOR:?}"
here=$(cd "$(dirname "$0")" && pwd)
case $INTEGRATOR in rkc | heun) ;; *) echo "run_case.sh: INTEGRATOR=$INTEGRATOR: expected rkc or heun" >&2; exit 2 ;; esac
mkdir -p "$DIR"
ln -sf "$(realpath --relative-to="$DIR" "$PACKING")" "$DIR/packing.h5"
cp "$(dirname "$PACKING")/pack.json" "$DIR/pack.json"
DIR=$DIR GEOMETRY=reference-cell ROOT=$ROOT NAME=$(basename "$DIR") STEP_TOLERANCE=$STEP_TOLERANCE \
  PROBE_RADIUS=${PROBE_RADIUS:-5e-7} DWELL=${DWELL:-36000} PARTICLES=${PARTICLES:-0} SEED=${SEED:-1} \
  EFFECTS=${EFFECTS-thermal_expansion,temperature_dependent_elasticity,norton_creep,tgo_growth} \
  bash "$ROOT/pipelines/tbc/make_scene.sh"
# The integrator: one key after step_tolerance in [solver] (make_scene.sh does not set it).
grep -q '^step_tolerance = ' "$DIR/scene.toml" || { echo "run_case.sh: no step_tolerance in $DIR/scene.toml" >&2; exit 1; }
sed -i -e '/^creep_integrator = /d' -e "/^step_tolerance = /a creep_integrator = \"$INTEGRATOR\"" "$DIR/scene.toml"
log=$DIR/log.simulate
"$BIN/simulate" "$DIR/scene.toml" -o "$DIR/results.h5" --summary "$DIR/simulate.json" 2> "$log" || { cat "$log" >&2; exit 1; }
log=$DIR/log.report
"$BIN/post" -q report "$DIR/results.h5" --stage pack="$DIR/pack.json" --stage simulate="$DIR/simulate.json" \
  --run "$DIR/run.json" --times "$(cat "$DIR/points")" --edge-margin "${EDGE_MARGIN:-2e-6}" --title "accuracy study: $(basename "$DIR")" \
  -o "$DIR/report.json" 2> "$log" || { cat "$log" >&2; exit 1; }
awk -f "$here/flatten_json.awk" "$DIR/report.json" > "$DIR/flat.txt"
DIR=$DIR BIN=$BIN POINTS=${POINTS:-A D} WINDOWS=${WINDOWS:-} bash "$here/measure.sh"
[[ ${KEEP_RESULTS:-} == 1 ]] || rm -f "$DIR/results.h5"
echo "run: $(basename "$DIR"): $(grep -o '"seconds": *[0-9.e+-]*' "$DIR/simulate.json" | head -1)"
