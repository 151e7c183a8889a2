#!/usr/bin/env bash
# Seed ensembles of the TBC cell (issue 8, `make ensemble`): the cell's probe, window and layer-mean
# values carry a packing scatter that one run cannot average out (at 45k discs one packing's worst
# window is 4 % off another's). An ensemble run is the mean over K packing seeds at one size; its
# scatter falls as 1/sqrt(K). This script
#   1. averages each size's K seed runs into one ensemble run ens-n<N> (values: the mean over the
#      seeds; particle counts behind a probe or window: the smallest over the seeds; mean radius: the
#      mean over the seeds);
#   2. takes as the reference either the finest ensemble's means (AGAINST=finest, the default) or
#      the values extrapolated from the ensemble means (AGAINST=extrapolation; errors.awk:
#      q = q* + c r^p, the least squares of the sweep's single-packing reference), written to
#      REF_OUT. Measured 2026-12-19 (README): the cell's values at D move non-monotonically with
#      size, the fitted order sits at a bound of its search, and the extrapolation is 5 % uncertain;
#      the finest ensemble is the better estimate (its own size error is not known);
#   3. gives the error of each ensemble mean and of each single seed run against that reference.
# Environment: RUNS (the seed runs' folder names under out/seeds, tbc-rkc-n<N>-t<TOL>-s<SEED>),
# REF_OUT (the reference file), FINEST_OUT (optional: the finest ensemble's means as "ref key value"
# lines, a reference the sweep can be measured against: make REFERENCE=...). Prints one line per
# ensemble and per seed run:
#   kind name particles seeds error error_probes error_windows error_means seconds_per_run
#   peak_rss_mb worst
# (kind: ensemble | single; error = max(probes, windows), relative as in errors.awk; seconds: pack +
# simulate of one run, the mean over the seeds; memory: of one run, the largest over the seeds).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${RUNS:?}" "${REF_OUT:?}"
source "$here/../../lib/json.sh"  # jget KEY FILE
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for name in $RUNS; do
  d=out/seeds/$name
  [[ -f $d/measures.txt && -f $d/simulate.json && -f $d/pack.json ]] || { echo "ensemble.sh: $d: missing measures.txt, simulate.json or pack.json" >&2; exit 1; }
  n=$(echo "$name" | sed 's/.*-n\([0-9]*\)-.*/\1/'); tol=$(echo "$name" | sed 's/.*-t\(.*\)-s[0-9]*$/\1/')
  r=$(awk -v r="$(jget mean_radius "$d/pack.json")" 'BEGIN { printf "%.6g", r * 1e6 }')
  s=$(awk -v a="$(jget seconds "$d/simulate.json")" -v b="$(jget seconds "$d/pack.json")" 'BEGIN { printf "%.2f", a + b }')
  m=$(awk -v a="$(jget peak_rss_mb "$d/simulate.json")" -v b="$(jget peak_rss_mb "$d/pack.json")" 'BEGIN { printf "%.1f", (a + 0 > b + 0 ? a : b) }')
  echo "$name $n $r $tol $s $m" >> "$tmp/runs"
  awk -v n="$name" '{ print n, $1, $2 }' "$d/measures.txt" >> "$tmp/long"
done
# ensemble means: manifest lines "ens-n<N> rkc N r tol" (the fit's runs) and "name seed N r tol"
awk 'FNR == NR { n[$1] = $2; r[$1] = $3; t[$1] = $4; K[$2]++; R[$2] += $3; S[$2] += $5; T[$2] = $4; if ($6 + 0 > M[$2]) M[$2] = $6 + 0; next }
     { N = n[$1]; k = $2; e = "ens-n" N
       if (k ~ /\.count$/) { if (!((e, k) in c) || $3 + 0 < c[e, k] + 0) c[e, k] = $3 }
       else { sum[e, k] += $3; cnt[e, k]++ }
       print }
     END {
       for (N in K) printf "ens-n%s rkc %s %.6g %s\n", N, N, R[N] / K[N], T[N] > MANIFEST
       for (a in n) printf "%s seed %s %s %s\n", a, n[a], r[a], t[a] > MANIFEST
       for (key in sum) { split(key, p, SUBSEP); if (cnt[key] == K[substr(p[1], 6)]) printf "%s %s %.10g\n", p[1], p[2], sum[key] / cnt[key] }
       for (key in c) { split(key, p, SUBSEP); printf "%s %s %s\n", p[1], p[2], c[key] }
       for (N in K) printf "%s %d %.2f %.1f\n", N, K[N], S[N] / K[N], M[N] > INFO
     }' MANIFEST="$tmp/manifest" INFO="$tmp/info" "$tmp/runs" "$tmp/long" > "$tmp/all"
sort -k3n -o "$tmp/manifest" "$tmp/manifest"
# the finest ensemble's means: the reference when AGAINST=finest, and FINEST_OUT for the sweep
finest=$(awk '$2 == "rkc" { if ($3 + 0 > n) { n = $3 + 0; f = $1 } } END { print f }' "$tmp/manifest")
awk -v f="$finest" '$1 == f && $2 !~ /\.count$/ { print "ref", $2, $3 }' "$tmp/all" | sort > "$tmp/finest"
if [[ -n ${FINEST_OUT:-} ]]; then
  { echo "# the mean of the seed ensemble $finest (ensemble.sh): $(wc -l < "$tmp/finest") values"; cat "$tmp/finest"; } > "$FINEST_OUT.tmp"
  mv "$FINEST_OUT.tmp" "$FINEST_OUT"
fi
case ${AGAINST:-finest} in
  finest) ref_in=$tmp/finest ;;
  extrapolation) ref_in= ;;
  *) echo "ensemble.sh: AGAINST=$AGAINST: expected finest or extrapolation" >&2; exit 2 ;;
esac
awk -v REF_OUT="$REF_OUT" -v REF_IN="$ref_in" -f "$here/errors.awk" "$tmp/manifest" "$tmp/all" > "$tmp/errors"
awk 'FILENAME == ARGV[1] { K[$1] = $2; sec[$1] = $3; mem[$1] = $4; next }
     FILENAME == ARGV[2] { n[$1] = $3; next }
     FILENAME == ARGV[3] { s[$1] = $5; m[$1] = $6; next }
     { N = n[$1]; kind = $1 ~ /^ens-/ ? "ensemble" : "single"
       printf "%s %s %s %d %s %s %s %s %s %s %s\n", kind, $1, N, kind == "ensemble" ? K[N] : 1, $2, $3, $4, $5,
              kind == "ensemble" ? sec[N] : s[$1], kind == "ensemble" ? mem[N] : m[$1], $11 }' "$tmp/info" "$tmp/manifest" "$tmp/runs" "$tmp/errors" |
  sort -k1,1 -k3n -k2
