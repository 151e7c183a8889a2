#!/usr/bin/env bash
# Writes the scene of a main-job run (issue 7) from data/scenes/tbc_cycle.toml.in, and run.json (the
# run in words, for post report). Called by pipelines/tbc/Makefile; every input is an environment
# variable (the Makefile's of the same name):
#   DIR         output folder (holds packing.h5; scene.toml and run.json are written there)
#   GEOMETRY    reference-cell | sem (sem: probes from DIR/labels_interfaces.csv, see below)
#   EFFECTS     comma list of effects (docs/effects.md); empty: elastic, no thermal load
#   PLANE       stress | strain (the scene's top-level plane key; norton_creep follows it)
#   SOLVER      implicit | explicit;  SYMMETRY (bottom, left) and RIGHT: bc types
#   DWELL       dwell [s] (36000 = the reference cycle preset; else a temperature table)
#   CYCLES      number of thermal cycles (1 default; N > 1: the cycle repeated back to back, cycle
#               points A1..D1, A2..D2, ..., output times repeated per cycle; docs/thermal_cycles.md)
#   PROBE_RADIUS averaging radius [m] of P1..P6 (at least 2.5 mean disc radii from DIR/pack.json);  STEP_TOLERANCE time-loop error per step
#   PROBE_FIT_RADIUS radius [m] of the fit that recovers the probe values (empty: simulate's default,
#               three probe radii and at least eight disc radii)
#   HEAT_FRAMES frames per ramp;  DWELL_FRAMES uniform frames in the dwell (plus early log-spaced)
#   CREEP_STRESS zhou (the paper's: each particle creeps with its own Zhou stress) | halo (the
#               creep-accuracy configuration, docs/effects.md: norton_creep stress_smoothing = "halo"
#               and stress_volume = "laguerre_load_centres")
#   CREEP_CALIBRATION none (default) | uniform_states: norton_creep stress_calibration (each
#               particle's reading corrected on uniform states of its own layer, docs/effects.md)
#   CREEP_ROTATION compatible (default) | none (the paper's): norton_creep eigen_rotation (the beams' stress-free
#               end rotations follow the creep strain's compatible rotation, docs/effects.md)
#   ROOT        the repository root;  NAME, PARTICLES, SEED, EDGES, GRADING (copied into run.json)
# Output: DIR/scene.toml (rewritten only when it changes, so an unchanged scene does not rerun
# simulate), DIR/run.json, DIR/points (the cycle points A..D as A=T,B=T,...), DIR/zoom (x0,y0,x1,y1
# in um of the top-coat zoom).
set -euo pipefail
: "${DIR:?}" "${GEOMETRY:?}" "${ROOT:?}"
EFFECTS=${EFFECTS-thermal_expansion,temperature_dependent_elasticity,norton_creep,tgo_growth}
PLANE=${PLANE:-stress} SOLVER=${SOLVER:-implicit} SYMMETRY=${SYMMETRY:-mirror} RIGHT=${RIGHT:-mirror_coupled}
DWELL=${DWELL:-36000} PROBE_RADIUS=${PROBE_RADIUS:-2.5e-7} STEP_TOLERANCE=${STEP_TOLERANCE:-1e-2}
HEAT_FRAMES=${HEAT_FRAMES:-10} DWELL_FRAMES=${DWELL_FRAMES:-20} CREEP_STRESS=${CREEP_STRESS:-halo}
CREEP_CALIBRATION=${CREEP_CALIBRATION:-none} CREEP_ROTATION=${CREEP_ROTATION:-compatible} CYCLES=${CYCLES:-1}
die() { echo "make_scene.sh: $*" >&2; exit 2; }

case $PLANE in stress | strain) ;; *) die "PLANE=$PLANE: expected stress or strain" ;; esac
case $SOLVER in implicit | explicit) ;; *) die "SOLVER=$SOLVER: expected implicit or explicit" ;; esac
case $CREEP_STRESS in zhou | halo) ;; *) die "CREEP_STRESS=$CREEP_STRESS: expected zhou or halo" ;; esac
case $CREEP_CALIBRATION in none | uniform_states) ;; *) die "CREEP_CALIBRATION=$CREEP_CALIBRATION: expected none or uniform_states" ;; esac
case $CREEP_ROTATION in none | compatible) ;; *) die "CREEP_ROTATION=$CREEP_ROTATION: expected none or compatible" ;; esac
volume_line=""
[[ $CREEP_STRESS == halo ]] && volume_line='stress_volume = "laguerre_load_centres"  # CREEP_STRESS=halo (docs/effects.md, creep accuracy)'
IFS=, read -r -a effects <<< "$EFFECTS"
has() { local e; for e in "${effects[@]}"; do [[ $e == "$1" ]] && return 0; done; return 1; }
awk -v d="$DWELL" 'BEGIN { exit !(d + 0 > 0) }' || die "DWELL=$DWELL: expected a dwell > 0 s"
[[ $CYCLES =~ ^[0-9]+$ ]] && (( CYCLES >= 1 )) || die "CYCLES=$CYCLES: expected a whole number >= 1 of thermal cycles"

rel() { realpath --relative-to="$DIR" "$1"; }
source "$ROOT/pipelines/lib/json.sh"  # jget KEY FILE
# Cycle: heat 25 -> 1100 degC in 300 s, dwell, cool in 300 s (docs/conventions.md).
read -r A B C D < <(awk -v d="$DWELL" 'BEGIN { printf "%.10g %.10g %.10g %.10g\n", 300, 300 + d / 2, 300 + d, 600 + d }')
if awk -v d="$DWELL" 'BEGIN { exit !(d == 36000) }'; then
  temperature='preset = "reference_cycle"      # 25 -> 1100 degC in 300 s, 10 h dwell, 1100 -> 25 degC in 300 s'
else
  temperature="times = [0, 300, $C, $D]       # shortened dwell (DWELL = $DWELL s)
values = [25, 1100, 1100, 25]"
fi
(( CYCLES > 1 )) && temperature+="
cycles = $CYCLES                     # the cycle repeated back to back (CYCLES)"
# Output times: every 300/HEAT_FRAMES s on the ramps; in the dwell log-spaced from 30 s (creep
# relaxes within minutes) plus DWELL_FRAMES uniform ones; A, B, C, D exactly; the same in every
# cycle, shifted by its start (k - 1) (600 + DWELL) s.
times=$(awk -v d="$DWELL" -v nh="$HEAT_FRAMES" -v nd="$DWELL_FRAMES" -v B="$B" -v nc="$CYCLES" 'BEGIN {
  n = 0; t[n++] = 0
  for (k = 0; k < nc; ++k) {
    o = k * (600 + d)
    for (i = 1; i <= nh; ++i) { t[n++] = o + 300 * i / nh; t[n++] = o + 300 + d + 300 * i / nh }
    for (s = 30; s < d; s *= 2) t[n++] = o + 300 + s
    for (i = 1; i <= nd; ++i) t[n++] = o + 300 + d * i / nd
    t[n++] = o + B
  }
  for (i = 0; i < n; ++i) printf "%.10g\n", t[i] }' | sort -g -u | paste -sd, | sed 's/,/, /g')
# The cycle points: A..D for one cycle, A1..D1, A2..D2, ... for several.
points=$(awk -v d="$DWELL" -v nc="$CYCLES" 'BEGIN {
  for (k = 1; k <= nc; ++k) {
    o = (k - 1) * (600 + d); s = (nc > 1) ? k : ""; sep = (k > 1) ? "," : ""
    printf "%sA%s=%.10g,B%s=%.10g,C%s=%.10g,D%s=%.10g", sep, s, o + 300, s, o + 300 + d / 2, s, o + 300 + d, s, o + 600 + d
  } }')

# Probe size from the packing's disc size: radius max(PROBE_RADIUS, 2.5 mean disc radii) (at
# packing fraction 0.85 about five disc centres inside), so that a coarse packing still puts discs
# in every probe; the mean radius from pack's summary DIR/pack.json (`mean_radius`).
pack_json="$DIR/pack.json"
[[ -f $pack_json ]] || die "$pack_json: missing (pack --summary writes it)"
mean_radius=$(jget mean_radius "$pack_json")
awk -v r="$mean_radius" 'BEGIN { exit !(r + 0 > 0) }' || die "$pack_json: mean_radius '$mean_radius': expected a radius > 0 m"
read -r probe_radius probe_offset < <(awk -v p="$PROBE_RADIUS" -v r="$mean_radius" 'BEGIN {
  a = 2.5 * r; R = (p > a) ? p : a; o = (R > 3e-7) ? R : 3e-7; printf "%.6g %.6g\n", R, o }')
# Probes P1..P6 (docs/conventions.md, case 3): BC 0.3 um below the BC/TGO interface, TGO
# mid-thickness, TC 0.3 um above the TGO/TC interface, at the peak (x = 0) and the valley (x = 6
# um). For an SEM cell the same at the columns where the BC/TGO interface is highest (peak) and
# lowest (valley), from sem2mesh's labels_interfaces.csv; there the BC and TC probes sit
# max(0.3 um, probe radius) off the interfaces, so that the probe's disc lies in its own layer.
if [[ $GEOMETRY == reference-cell ]]; then
  probes="P1 BC 0 20.7e-6
P2 BC 6e-6 10.7e-6
P3 TGO 0 23.5e-6
P4 TGO 6e-6 13.5e-6
P5 TC 0 26.3e-6
P6 TC 6e-6 16.3e-6"
  zoom="0,26.5,12,36"
  geometry_words="analytic reference cell, 12 x 36 um (docs/conventions.md case 3)"
elif [[ $GEOMETRY == sem ]]; then
  csv="$DIR/labels_interfaces.csv"
  [[ -f $csv ]] || die "$csv: missing (sem2mesh writes it)"
  probes=$(awk -F, -v off="$probe_offset" '$1 ~ /^[-+0-9.eE]+$/ { if (!seen || $2 > pb) { pb = $2; xp = $1; tp = $3 } if (!seen || $2 < vb) { vb = $2; xv = $1; tv = $3 } seen = 1 }
    END { if (!seen) exit 1
          printf "P1 BC %.6g %.6g\nP2 BC %.6g %.6g\n", xp, pb - off, xv, vb - off
          printf "P3 TGO %.6g %.6g\nP4 TGO %.6g %.6g\n", xp, (pb + tp) / 2, xv, (vb + tv) / 2
          printf "P5 TC %.6g %.6g\nP6 TC %.6g %.6g\n", xp, tp + off, xv, tv + off }' "$csv") || die "$csv: no interface rows"
  meta="$DIR/labels.json"
  [[ -f $meta ]] || die "$meta: missing (sem2mesh writes it)"
  zoom=$(awk -F, -v w="$(jget width_px "$meta")" -v h="$(jget height_px "$meta")" -v px="$(jget pixel_size "$meta")" \
    '$1 ~ /^[-+0-9.eE]+$/ && $3 > m { m = $3 } END { printf "0,%.3f,%.3f,%.3f", (m + 5e-7) * 1e6, w * px * 1e6, h * px * 1e6 }' "$csv")
  geometry_words="SEM image through sem2mesh: $(jget source "$meta"), $(jget width_px "$meta") x $(jget height_px "$meta") px of $(jget pixel_size "$meta") m"
else
  die "GEOMETRY=$GEOMETRY: expected reference-cell or sem"
fi

tmp=$(mktemp "$DIR/.scene.XXXXXX")
trap 'rm -f "$tmp"' EXIT
sed -e "s|@PACKING@|packing.h5|" -e "s|@CALIBRATION@|$(rel "$ROOT/data/calibration/rcp_s0.3.json")|" \
    -e "s|@MATERIALS@|$(rel "$ROOT/data/materials/tbc_paper.toml")|" -e "s|@SYMMETRY@|$SYMMETRY|g" -e "s|@RIGHT@|$RIGHT|" \
    -e "s|@SOLVER@|$SOLVER|" -e "s|@PLANE@|$PLANE|" -e "s|@STEP_TOLERANCE@|$STEP_TOLERANCE|" "$ROOT/data/scenes/tbc_cycle.toml.in" |
  awk -v t="$temperature" -v v="$volume_line" '$0 == "@TEMPERATURE@" { print t; next }
    { print } /^plane = / && v != "" { print v }' > "$tmp"
{
  echo
  echo "[output]"
  echo "times = [$times]"
  echo
  echo "# Restart file every 10 min of wall time (and on Ctrl-C / SIGTERM); make resumes from it"
  echo "[checkpoint]"
  echo "every_minutes = 10"
  echo
  echo "# Effects (EFFECTS = $EFFECTS; docs/effects.md)"
  for e in "${effects[@]}"; do
    [[ -z $e ]] && continue
    echo "[effects.$e]"
    if [[ $e == norton_creep ]]; then
      [[ $CREEP_STRESS == halo ]] && echo 'stress_smoothing = "halo"' || echo 'stress_smoothing = "none"  # CREEP_STRESS=zhou: the paper'"'"'s'
    fi
    if [[ $e == norton_creep && $CREEP_CALIBRATION != none ]]; then echo "stress_calibration = \"$CREEP_CALIBRATION\""; fi
    if [[ $e == norton_creep ]]; then echo "eigen_rotation = \"$CREEP_ROTATION\""; fi
  done
  echo
  echo "# Probes: the mean over the particles of the layer within the radius (docs/formats.md)"
  while read -r name layer x y; do
    printf '[[probe]]\nname = "%s"\nx = %s\ny = %s\nlayer = "%s"\nradius = %s\n' "$name" "$x" "$y" "$layer" "$probe_radius"
    [[ -z ${PROBE_FIT_RADIUS:-} ]] || printf 'fit_radius = %s\n' "$PROBE_FIT_RADIUS"
  done <<< "$probes"
} >> "$tmp"
if ! cmp -s "$tmp" "$DIR/scene.toml"; then mv "$tmp" "$DIR/scene.toml"; fi
echo "$points" > "$DIR/points"
echo "$zoom" > "$DIR/zoom"

offset_words=""
[[ $GEOMETRY == sem ]] && offset_words="; BC and TC probes max(0.3 um, probe radius) off the interfaces"
# run.json: the run in words (copied into report.json's `run`).
json_list() { local s="" e; for e in "$@"; do [[ -n $e ]] && s+="${s:+, }\"$e\""; done; echo "[$s]"; }
cat > "$DIR/run.json" <<EOF
{
  "name": "${NAME:-$(basename "$DIR")}",
  "geometry": "$geometry_words",
  "particles_requested": ${PARTICLES:-0},
  "seed": ${SEED:-1},
  "packing_edges": "${EDGES:-cut}",
  "grading": $( [[ -n ${GRADING:-} ]] && echo "\"$GRADING\"" || echo null ),
  "effects": $(json_list "${effects[@]}"),
  "plane": "$PLANE",
  "solver": "$SOLVER",
  "creep_stress": "$CREEP_STRESS",
  "creep_calibration": "$CREEP_CALIBRATION",
  "creep_rotation": "$CREEP_ROTATION",
  "bc": "bottom, left: $SYMMETRY; right: $RIGHT; top free",
  "dwell_seconds": $DWELL,
  "cycles": $CYCLES,
  "cycle_points": "$(echo "$points" | sed 's/,/, /g') s",
  "probe_radius": $probe_radius,
  "probe_radius_requested": $PROBE_RADIUS,
  "probe_size_rule": "probe radius max(PROBE_RADIUS, 2.5 mean disc radii)$offset_words",
  "mean_disc_radius": $mean_radius,
  "probe_offset": $( [[ $GEOMETRY == sem ]] && echo "$probe_offset" || echo null ),
  "probe_fit_radius": ${PROBE_FIT_RADIUS:-null},
  "step_tolerance": $STEP_TOLERANCE,
  "output_times": $(echo "$times" | awk -F, '{ print NF }')
}
EOF
