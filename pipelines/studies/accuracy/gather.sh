#!/usr/bin/env bash
# Writes the CSV of the accuracy study (issue 8) to stdout from the run folders. Environment (set by
# the Makefile): RUNS (TBC run names under out/runs), REFERENCE (the finest TBC run), ELASTIC (the
# elastic-check JSONs), CREEP (the effects_validation creep JSON, or empty).
# Columns:
#   case, route (implicit-rkc | implicit-heun | explicit | implicit), integrator, particles,
#   mean_radius_um, tolerance (the route's accuracy knob: the creep step tolerance; explicit: the
#   relaxation residual), step_tolerance, seconds (wall: pack + simulate), simulate_seconds,
#   pack_seconds, peak_rss_mb (the larger of pack's and simulate's), creep_steps, rejected_steps,
#   factorisations, error (TBC: the larger of error_probes and error_layers; theory cases: the
#   check's max relative error), error_probes, error_layers, error_means (compare.awk), error_same_n
#   (TBC: against the RKC run of the same packing at the tightest tolerance: the time-step error
#   alone), probes_compared (probe values at A, D non-null in both runs, of 12: a probe with no
#   particle of its layer within PROBE_RADIUS, e.g. P1/P3 at 1,000 discs, or P5/P6 in the oxide at D,
#   is left out), reference (what the error is against), name
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
jget() { grep -o "\"$1\": *[^,}]*" "$2" | head -1 | sed -e 's/^[^:]*: *//' -e 's/^"//' -e 's/"$//'; }
ref_dir=out/runs/$REFERENCE
tight=${REFERENCE##*-t}
echo "case,route,integrator,particles,mean_radius_um,tolerance,step_tolerance,seconds,simulate_seconds,pack_seconds,peak_rss_mb,creep_steps,rejected_steps,factorisations,error,error_probes,error_layers,error_means,error_same_n,probes_compared,reference,name"
for name in $RUNS; do
  d=out/runs/$name
  integ=$(echo "$name" | cut -d- -f2); n=$(echo "$name" | sed 's/.*-n\([0-9]*\)-t.*/\1/'); tol=${name##*-t}
  read -r ep el em nc < <(awk -f "$here/compare.awk" "$ref_dir/flat.txt" "$d/flat.txt")
  same=out/runs/tbc-rkc-n$n-t$tight
  if [[ -f $same/flat.txt ]]; then
    read -r sp sl _ _ < <(awk -f "$here/compare.awk" "$same/flat.txt" "$d/flat.txt")
    es=$(awk -v a="$sp" -v b="$sl" 'BEGIN { printf "%.6g", (a > b ? a : b) }')
  else es=""; fi
  ss=$(jget seconds "$d/simulate.json"); ps=$(jget seconds "$d/pack.json")
  sm=$(jget peak_rss_mb "$d/simulate.json"); pm=$(jget peak_rss_mb "$d/pack.json")
  awk -v OFS=, -v name="$name" -v integ="$integ" -v n="$(jget particles "$d/simulate.json")" \
      -v r="$(jget mean_radius "$d/pack.json")" -v tol="$tol" -v ss="$ss" -v ps="$ps" -v sm="$sm" -v pm="$pm" \
      -v steps="$(jget creep_steps "$d/simulate.json")" -v rej="$(jget rejected_steps "$d/simulate.json")" \
      -v fac="$(jget factorisations "$d/simulate.json")" -v ep="$ep" -v el="$el" -v em="$em" -v es="$es" -v nc="$nc" -v ref="$REFERENCE" \
      'BEGIN { e = ep > el ? ep : el
               print "tbc_cell", "implicit-" integ, integ, n, sprintf("%.4g", r * 1e6), tol, tol, sprintf("%.2f", ss + ps),
                     sprintf("%.2f", ss), sprintf("%.2f", ps), sprintf("%.1f", sm > pm ? sm : pm), steps, rej, fac,
                     sprintf("%.4g", e), sprintf("%.4g", ep), sprintf("%.4g", el), sprintf("%.4g", em), es, nc, ref, name }'
done
# Elastic check: the explicit route (dynamic relaxation to a residual of 1e-8) and the implicit one on
# the same packing; error: E against the target 183 GPa (the explicit route's E differs from the
# implicit's by at most explicit_implicit_rel_diff, added). Memory: the whole check's peak.
for f in $ELASTIC; do
  t=${f%.json}.time
  awk -v OFS=, -v n="$(jget particles "$f")" -v e="$(jget E_rel_error "$f")" -v d="$(jget explicit_implicit_rel_diff "$f")" \
      -v xs="$(jget explicit_seconds "$f")" -v fs="$(jget implicit_factorisation_seconds "$f")" -v so="$(jget implicit_solve_seconds "$f")" \
      -v m="$(awk '{ print $1 / 1024 }' "$t")" -v steps="$(jget explicit_steps "$f")" -v name="$(basename "$f" .json)" \
      'BEGIN { print "elastic_tension", "explicit", "", n, "", "1e-8", "", sprintf("%.3f", xs), sprintf("%.3f", xs), "", sprintf("%.1f", m), steps, "", "",
                     sprintf("%.4g", e + d), "", "", "", "", "", "theory: E = 183 GPa", "elastic-" name
               print "elastic_tension", "implicit", "", n, "", "", "", sprintf("%.3f", fs + so), sprintf("%.3f", fs + so), "", sprintf("%.1f", m), 1, "", 1,
                     sprintf("%.4g", e), "", "", "", "", "", "theory: E = 183 GPa", "elastic-" name }'
done
# Creep checks against theory (effects_validation creep: 1,000 discs, step tolerance 1e-3, RKC).
if [[ -n ${CREEP:-} ]]; then
  t=${CREEP%.json}.time
  m=$(awk '{ print $1 / 1024 }' "$t")
  awk -f "$here/flatten_json.awk" "$CREEP" | awk -v OFS=, -v m="$m" '
    { split($1, k, "."); v[k[1], k[2]] = $2; if (!(k[1] in seen)) { seen[k[1]] = 1; order[++n] = k[1] } }
    END { for (i = 1; i <= n; ++i) { c = order[i]
            print c, "implicit-rkc", "rkc", v[c, "particles"], "", "1e-3", "1e-3", sprintf("%.3f", v[c, "wall_seconds"]),
                  sprintf("%.3f", v[c, "wall_seconds"]), "", sprintf("%.1f", m), v[c, "creep_steps"], v[c, "rejected_steps"], "",
                  sprintf("%.4g", v[c, "max_rel_error"]), "", "", "", "", "", "theory", "creep-" c } }'
fi
