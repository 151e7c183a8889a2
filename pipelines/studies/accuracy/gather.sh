#!/usr/bin/env bash
# Writes the CSV of the accuracy study (issue 8) to stdout from the run folders. Environment (set by
# the Makefile): RUNS (TBC run names under out/runs), ELASTIC (the elastic-check JSONs), CREEP (the
# creep-sweep JSONs of effects_validation study, each with a .time beside), REF_OUT (where
# errors.awk writes the extrapolated reference and the fitted orders), REF_IN (optional: a reference
# file of "ref key value" lines, the seed-ensemble mean of ensemble.sh, used instead of the
# extrapolation), FEM_RUNS (the runs of the FEM's variant: no oxide growth, each with fem.txt of
# run_case.sh) and REF_OUT_FEM (their own extrapolation's file).
# Cases: tbc_cell (the main job's model, all four effects), tbc_cell_nogrowth (the FEM's variant,
# errors against its own extrapolation), tbc_cell_nogrowth_vs_fem (the same runs, error = error_fem).
# Columns:
#   case, route (implicit-rkc | implicit-heun | explicit | implicit), integrator, particles,
#   mean_radius_um, tolerance (the route's accuracy knob: implicit: the creep step tolerance;
#   explicit: the relaxation residual), step_tolerance, relaxation_tolerance, seconds (wall: TBC
#   pack + simulate; creep: the whole effects_validation call), simulate_seconds, pack_seconds,
#   peak_rss_mb (TBC: the larger of pack's and simulate's), creep_steps, rejected_steps,
#   factorisations, relaxation_steps, error (TBC: max(error_probes, error_windows) against the
#   extrapolated converged values, errors.awk; theory cases: the case's max relative error against
#   theory), error_probes, error_windows, error_means, error_same_n (TBC: against the RKC run of the
#   same packing at the tightest tolerance: the step error alone), error_size (TBC: that tightest run
#   against the extrapolation: the size error alone), compared (quantities compared),
#   probe_min_count / window_min_count (the fewest particles behind one probe / window value), worst
#   (TBC: the probe or window of the largest error), error_probes_A / _D, error_windows_A / _D (the
#   probe and window errors at A and at D alone), error_fem (the FEM's variant: the larger of
#   error_fem_A and error_fem_D, each the report's fem.worst ratio at that point: the largest
#   |ours - FEM| of sigma_xx and sigma_yy over P1..P6 over the FEM's largest |value| there, the
#   measure of post fem-table), fem_worst (point, probe and component of error_fem),
#   reference (what the error is against), name
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../lib/json.sh"  # jget KEY FILE
echo "case,route,integrator,particles,mean_radius_um,tolerance,step_tolerance,relaxation_tolerance,seconds,simulate_seconds,pack_seconds,peak_rss_mb,creep_steps,rejected_steps,factorisations,relaxation_steps,error,error_probes,error_windows,error_means,error_same_n,error_size,compared,probe_min_count,window_min_count,worst,error_probes_A,error_probes_D,error_windows_A,error_windows_D,error_fem,error_fem_A,error_fem_D,fem_worst,reference,name"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# what a given reference is called in the rows (the TBC runs' and the ensembles')
[[ -n ${REF_IN:-} ]] && ref_in_label="the seed-ensemble mean of $(basename "$REF_IN") ($(head -1 "$REF_IN" | sed -e 's/^# *//' -e 's/,/;/g'))"
# --- TBC cell: manifest + all measures, errors against the extrapolation (errors.awk).
# tbc_rows CASE RUNS REF_OUT REF_IN: one row per run of CASE.
tbc_rows() {
  local case=$1 runs=$2 ref_out=$3 ref_in=$4 name d integ tol r e ep ew em esn es nc pm wm worst ext refw ss ps sm pm2 fa fd fw fe
  [[ -n ${runs// /} ]] || return 0
  rm -f "$tmp/manifest" "$tmp/long"
  for name in $runs; do
    d=out/runs/$name
    integ=$(echo "$name" | cut -d- -f2); [[ $integ == fem ]] && integ=rkc; tol=${name##*-t}
    r=$(awk -v r="$(jget mean_radius "$d/pack.json")" 'BEGIN { printf "%.6g", r * 1e6 }')
    echo "$name $integ $(jget particles "$d/simulate.json") $r $tol" >> "$tmp/manifest"
    awk -v n="$name" '{ print n, $1, $2 }' "$d/measures.txt" >> "$tmp/long"
  done
  awk -v REF_OUT="$ref_out" -v REF_IN="$ref_in" -v FIT_TOL="${FIT_TOLERANCE:-}" -f "$here/errors.awk" "$tmp/manifest" "$tmp/long" > "$tmp/errors"
  refw=$(awk '$1 == "sizes" { $1 = ""; s = $0 } $1 == "tolerance" { t = $2 } $1 == "extrapolated" { e = $2 } $1 == "finest" { f = $2 }
    END { gsub(/^ /, "", s); gsub(/ /, "/", s); print (e == 1 ? "extrapolated from " s " discs at tol " t : "the finest run " f " (not extrapolated)") }' "${ref_out:-/dev/null}")
  [[ -n $ref_in ]] && refw=$ref_in_label
  while read -r name e ep ew em esn es nc pm wm worst epa epd ewa ewd; do
    d=out/runs/$name
    integ=$(echo "$name" | cut -d- -f2); [[ $integ == fem ]] && integ=rkc; tol=${name##*-t}
    ss=$(jget seconds "$d/simulate.json"); ps=$(jget seconds "$d/pack.json")
    sm=$(jget peak_rss_mb "$d/simulate.json"); pm2=$(jget peak_rss_mb "$d/pack.json")
    # against the FEM (run_case.sh's fem.txt, the report's fem.worst): the larger of A and D
    fa="" fd="" fw=""
    if [[ -f $d/fem.txt ]]; then
      fa=$(awk '$1 == "fem.worst.A.ratio" { print $2 }' "$d/fem.txt"); fd=$(awk '$1 == "fem.worst.D.ratio" { print $2 }' "$d/fem.txt")
      fw=$(awk '$1 == "fem.worst.A.ratio" { a = $2 } $1 == "fem.worst.A.at" { $1 = ""; aa = $0 } $1 == "fem.worst.D.ratio" { b = $2 } $1 == "fem.worst.D.at" { $1 = ""; bb = $0 }
        END { gsub(/^ /, "", aa); gsub(/^ /, "", bb); print (a + 0 >= b + 0 ? "A " aa : "D " bb) }' "$d/fem.txt")
    fi
    awk -v OFS=, -v case="$case" -v name="$name" -v integ="$integ" -v n="$(jget particles "$d/simulate.json")" \
        -v r="$(jget mean_radius "$d/pack.json")" -v tol="$tol" -v ss="$ss" -v ps="$ps" -v sm="$sm" -v pm="$pm2" \
        -v steps="$(jget creep_steps "$d/simulate.json")" -v rej="$(jget rejected_steps "$d/simulate.json")" \
        -v fac="$(jget factorisations "$d/simulate.json")" -v e="$e" -v ep="$ep" -v ew="$ew" -v em="$em" -v esn="$esn" -v es="$es" \
        -v nc="$nc" -v pmin="$pm" -v wmin="$wm" -v worst="$worst" -v epa="$epa" -v epd="$epd" -v ewa="$ewa" -v ewd="$ewd" -v ref="$refw" -v fa="$fa" -v fd="$fd" -v fw="$fw" -v femref="${FEM_LABEL:-the FEM}" \
        'function d(x) { return x == "-" ? "" : x }
         function g(x) { return x == "" ? "" : sprintf("%.4g", x) }
         BEGIN { fe = fa == "" ? "" : (fa + 0 > fd + 0 ? fa : fd)
                 row = sprintf("%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s", "implicit-" integ, integ, n, sprintf("%.4g", r * 1e6), tol, tol, "", sprintf("%.2f", ss + ps),
                       sprintf("%.2f", ss), sprintf("%.2f", ps), sprintf("%.1f", sm > pm ? sm : pm), steps, rej, fac, "")
                 print case, row, sprintf("%.4g", e), sprintf("%.4g", ep), sprintf("%.4g", ew), sprintf("%.4g", em), d(esn), d(es), nc, d(pmin), d(wmin), d(worst),
                       d(epa), d(epd), d(ewa), d(ewd), g(fe), g(fa), g(fd), fw, ref, name
                 # the same run against the FEM, as a row of its own (error = error_fem: the Pareto plot shows both)
                 if (fe != "") print case "_vs_fem", row, g(fe), g(fe), "", "", "", "", "", d(pmin), "", fw, "", "", "", "", g(fe), g(fa), g(fd), fw, femref, name }'
  done < "$tmp/errors"
}
tbc_rows tbc_cell "${RUNS:-}" "${REF_OUT:-}" "${REF_IN:-}"
# The FEM's variant (no oxide growth; run_case.sh with FEM): its own extrapolation (REF_OUT_FEM; a
# REFERENCE file is of the main variant and does not apply), and the error against the FEM.
FEM_LABEL="the FEM (pipelines/fem: creep; no oxide growth; largest |ours - FEM| of sigma_xx and sigma_yy over P1..P6 over the FEM's largest |value|; post report --fem)"
tbc_rows tbc_cell_nogrowth "${FEM_RUNS:-}" "${REF_OUT_FEM:-}" ""
# --- Seed ensembles (ensemble.sh's out/ensemble.txt, with the same reference as REF_IN): one row per
# ensemble mean, route implicit-rkc-mean-of-K; seconds: K runs (pack + simulate, the seeds' mean
# times K); the finest ensemble (the reference itself, error 0) is left out.
if [[ -n ${ENSEMBLE:-} ]]; then
  awk -v OFS=, -v tol="${ENSEMBLE_TOLERANCE:-}" -v ref="${ref_in_label:-}" \
    '$1 == "ensemble" && $5 + 0 > 0 {
       print "tbc_cell", "implicit-rkc-mean-of-" $4, "rkc", $3, "", tol, tol, "", sprintf("%.2f", $4 * $9), "", "", $10, "", "", "", "",
             sprintf("%.4g", $5), sprintf("%.4g", $6), sprintf("%.4g", $7), sprintf("%.4g", $8), "", "", "", "", "", $11, "", "", "", "", "", "", "", "", ref, $2 "-k" $4 }' "$ENSEMBLE"
fi
# --- Elastic check: the explicit route (dynamic relaxation to a residual of 1e-8) and the implicit one
# on the same packing; error: E against the target 183 GPa (the explicit route's E differs from the
# implicit's by at most explicit_implicit_rel_diff, added). Memory: the whole check's peak.
for f in $ELASTIC; do
  t=${f%.json}.time
  awk -v OFS=, -v n="$(jget particles "$f")" -v e="$(jget E_rel_error "$f")" -v d="$(jget explicit_implicit_rel_diff "$f")" \
      -v xs="$(jget explicit_seconds "$f")" -v fs="$(jget implicit_factorisation_seconds "$f")" -v so="$(jget implicit_solve_seconds "$f")" \
      -v m="$(awk '{ print $1 / 1024 }' "$t")" -v steps="$(jget explicit_steps "$f")" -v name="$(basename "$f" .json)" \
      'BEGIN { print "elastic_tension", "explicit", "", n, "", "1e-8", "", "1e-8", sprintf("%.3f", xs), sprintf("%.3f", xs), "", sprintf("%.1f", m), "", "", "", steps,
                     sprintf("%.4g", e + d), "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "theory: E = 183 GPa", "elastic-" name
               print "elastic_tension", "implicit", "", n, "", "", "", "", sprintf("%.3f", fs + so), sprintf("%.3f", fs + so), "", sprintf("%.1f", m), "", "", 1, "",
                     sprintf("%.4g", e), "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "theory: E = 183 GPa", "elastic-" name }'
done
# --- Creep sweep against theory (effects_validation study CASE particles= tolerance= route= ...):
# error = the case's max_rel_error (the gauge's particle-mean creep strain against the analytic one,
# creep_cases.hpp); seconds = the whole call (packing, calibration, run; /usr/bin/time).
for f in ${CREEP:-}; do
  t=${f%.json}.time
  route=$(jget route "$f"); integ=$(jget integrator "$f")
  [[ $(jget stress_smoothing "$f") == halo ]] && route=halo  # the creep-accuracy model
  awk -v OFS=, -v c="$(jget case "$f")" -v route="$route" -v integ="$integ" -v n="$(jget particles "$f")" \
      -v st="$(jget tolerance "$f")" -v rt="$(jget relaxation_tolerance "$f")" -v ws="$(jget wall_seconds "$f")" \
      -v m="$(awk '{ print $1 / 1024 }' "$t")" -v s="$(awk '{ print $2 }' "$t")" -v steps="$(jget creep_steps "$f")" \
      -v rej="$(jget rejected_steps "$f")" -v rs="$(jget relaxation_steps "$f")" -v e="$(jget max_rel_error "$f")" \
      -v name="creep-$(basename "$f" .json)" \
      'BEGIN { if (c !~ /^(shear|relaxation)$/) c = "tensile_" c
               r = route == "explicit" ? "explicit" : route == "halo" ? "implicit-" integ "-halo" : "implicit-" integ
               if (route == "halo") c = c "+halo"
               print c, r, integ, n, "", route == "explicit" ? rt : st, st, route == "explicit" ? rt : "", sprintf("%.3f", s), sprintf("%.3f", ws), "",
                     sprintf("%.1f", m), steps, rej, "", route == "explicit" ? rs : "", sprintf("%.6g", e), "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "theory", name }'
done
