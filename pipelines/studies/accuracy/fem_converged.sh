#!/usr/bin/env bash
# Does the lattice converge onto the FEM? The FEM variant's converged values (errors.awk's
# extrapolation of the no-growth runs, REF_FEM "ref probe.P.X value" lines) and its finest run
# (FINEST: its measures.txt) against the FEM's probes (FEM_PROBES: pipelines/fem fem_probes.json,
# flattened by flatten_json.awk), sigma_xx at the cycle points A and D. Normalised as post report's
# fem.worst: by the FEM's largest |sigma_xx|, |sigma_yy| over P1..P6 at the point. Prints one line per
# probe and point: "P X fem_MPa converged_MPa converged_minus_fem_pct finest_MPa finest_minus_fem_pct",
# then "worst_converged X P pct" per point.
# Usage: REF_FEM=out/reference_fem.txt FINEST=out/runs/<name>/measures.txt FEM_PROBES=... bash fem_converged.sh
set -euo pipefail
: "${REF_FEM:?}" "${FINEST:?}" "${FEM_PROBES:?}"
here=$(cd "$(dirname "$0")" && pwd)
for f in "$REF_FEM" "$FINEST" "$FEM_PROBES"; do [[ -f $f ]] || { echo "fem_converged.sh: $f: no such file" >&2; exit 1; }; done
awk -f "$here/flatten_json.awk" "$FEM_PROBES" |
  awk 'function abs(x) { return x < 0 ? -x : x }
       FILENAME == "-" && $1 ~ /^probes\.P[0-9]+\.[AD]\.sigma_(xx|yy)$/ { split($1, k, "."); if (abs($2) > s[k[3]]) s[k[3]] = abs($2)
                                                                       if (k[4] == "sigma_xx") fem[k[2], k[3]] = $2; next }
       FILENAME == ARGV[2] && $1 == "ref" && $2 ~ /^probe\./ { split($2, k, "."); q[k[2], k[3]] = $3; next }
       FILENAME == ARGV[3] && $1 ~ /^probe\.P[0-9]+\.[AD]$/ { split($1, k, "."); m[k[2], k[3]] = $2 }
       END { n = 0
             for (key in fem) { split(key, k, SUBSEP); P = k[1]; X = k[2]; if (!(s[X] > 0)) continue
               dq = (key in q) ? sprintf("%+.1f", 100 * (q[key] - fem[key]) / s[X]) : "-"
               dm = (key in m) ? sprintf("%+.1f", 100 * (m[key] - fem[key]) / s[X]) : "-"
               printf "%s %s %.1f %s %s %s %s\n", P, X, fem[key] / 1e6, (key in q) ? sprintf("%.1f", q[key] / 1e6) : "-", dq, (key in m) ? sprintf("%.1f", m[key] / 1e6) : "-", dm
               if (dq != "-" && abs(dq + 0) > w[X]) { w[X] = abs(dq + 0); wp[X] = P } }
             for (X in w) printf "worst_converged %s %s %.1f\n", X, wp[X], w[X] }' - "$REF_FEM" "$FINEST" | sort
