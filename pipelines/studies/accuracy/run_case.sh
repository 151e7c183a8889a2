#!/usr/bin/env bash
# One run of the accuracy study (issue 8): the TBC reference cell of pipelines/tbc over the reference
# thermal cycle, with the study's knobs. The scene is written by pipelines/tbc/make_scene.sh (called,
# not copied) and given the creep integrator; then simulate and post report. Environment:
#   DIR          run folder (created); PACKING  the packing to use (pack --reference-cell, packed
#                with the model's --edges and --grading)
#   BIN ROOT     the tools and the repository root
#   STEP_TOLERANCE  creep error per step;  INTEGRATOR  rkc | heun
#   MODEL_VARIABLES and each variable it names (pipelines/tbc/defaults.mk: EFFECTS, GRADING,
#                CREEP_STRESS, CREEP_ROTATION, PROBE_RADIUS, ...), set by the Makefile from that file
#                (required here: no second copy of the main job's defaults)
#   FEM          optional: the FEM's probes (pipelines/fem fem_probes.json): post report --fem, and
#                DIR/fem.txt (the report's fem.worst lines: per cycle point the largest |ours - FEM|
#                over the probes, sigma_xx and sigma_yy, over the FEM's largest |value|)
#   EDGE_MARGIN [m]  the fixed margin of the layers' interior means (post report --edge-margin)
#   WINDOWS POINTS   the fixed boxes and cycle points of measure.sh
#   SEED PARTICLES  as in pipelines/tbc;  KEEP_RESULTS=1 keeps results.h5 (else removed)
# Writes DIR/scene.toml, run.json, simulate.json, report.json, flat.txt (report.json as "key value"
# lines, flatten_json.awk), measures.txt (measure.sh: the probes, windows and means the errors use)
# and one log per stage.
set -euo pipefail
: "${DIR:?}" "${PACKING:?}" "${BIN:?}" "${ROOT:?}" "${STEP_TOLERANCE:?}" "${INTEGRATOR:?}"
here=$(cd "$(dirname "$0")" && pwd)
# the model variables (MODEL_VARIABLES, their names, exported with them by the Makefile; an empty
# value is a value: GRADING=)
[[ -n ${MODEL_VARIABLES:-} ]] || { echo "run_case.sh: MODEL_VARIABLES not set (the study's Makefile passes pipelines/tbc/defaults.mk)" >&2; exit 2; }
for v in $MODEL_VARIABLES; do
  [[ -v $v ]] || { echo "run_case.sh: $v is not set (the model comes from pipelines/tbc/defaults.mk through the study's Makefile)" >&2; exit 2; }
done
[[ -z ${FEM:-} || -f $FEM ]] || { echo "run_case.sh: FEM=$FEM: no such file (pipelines/fem's fem_probes.json)" >&2; exit 2; }
case $INTEGRATOR in rkc | heun) ;; *) echo "run_case.sh: INTEGRATOR=$INTEGRATOR: expected rkc or heun" >&2; exit 2 ;; esac
mkdir -p "$DIR"
ln -sf "$(realpath --relative-to="$DIR" "$PACKING")" "$DIR/packing.h5"
cp "$(dirname "$PACKING")/pack.json" "$DIR/pack.json"
DIR=$DIR GEOMETRY=reference-cell ROOT=$ROOT NAME=$(basename "$DIR") STEP_TOLERANCE=$STEP_TOLERANCE \
  PARTICLES=${PARTICLES:-0} SEED=${SEED:-1} bash "$ROOT/pipelines/tbc/make_scene.sh"
# The integrator: one key after step_tolerance in [solver] (make_scene.sh does not set it).
grep -q '^step_tolerance = ' "$DIR/scene.toml" || { echo "run_case.sh: no step_tolerance in $DIR/scene.toml" >&2; exit 1; }
sed -i -e '/^creep_integrator = /d' -e "/^step_tolerance = /a creep_integrator = \"$INTEGRATOR\"" "$DIR/scene.toml"
log=$DIR/log.simulate
"$BIN/simulate" "$DIR/scene.toml" -o "$DIR/results.h5" --summary "$DIR/simulate.json" 2> "$log" || { cat "$log" >&2; exit 1; }
log=$DIR/log.report
"$BIN/post" -q report "$DIR/results.h5" --stage pack="$DIR/pack.json" --stage simulate="$DIR/simulate.json" \
  --run "$DIR/run.json" --times "$(cat "$DIR/points")" --edge-margin "${EDGE_MARGIN:-2e-6}" --title "accuracy study: $(basename "$DIR")" \
  ${FEM:+--fem "$FEM"} -o "$DIR/report.json" 2> "$log" || { cat "$log" >&2; exit 1; }
awk -f "$here/flatten_json.awk" "$DIR/report.json" > "$DIR/flat.txt"
if [[ -n ${FEM:-} ]]; then
  grep '^fem\.worst\.' "$DIR/flat.txt" > "$DIR/fem.txt" || { echo "run_case.sh: $DIR/report.json: no fem.worst (post report --fem)" >&2; exit 1; }
fi
DIR=$DIR BIN=$BIN POINTS=${POINTS:-A D} WINDOWS=${WINDOWS:-} bash "$here/measure.sh"
[[ ${KEEP_RESULTS:-} == 1 ]] || rm -f "$DIR/results.h5"
echo "run: $(basename "$DIR"): $(grep -o '"seconds": *[0-9.e+-]*' "$DIR/simulate.json" | head -1)"
