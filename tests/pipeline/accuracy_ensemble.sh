#!/usr/bin/env bash
# The accuracy study's ensemble arithmetic (pipelines/studies/accuracy/ensemble.sh, errors.awk) on
# made-up seed runs whose answer is known: at mean radius r and seed s, each quantity is
#   q = q* (1 + a r) + s_sign d,   seeds 1 and 2 with s_sign = +1 and -1,
# so the 2-seed mean is q* (1 + a r) exactly, the extrapolation (order 1) gives q* back, and a
# single run is off by d more. Checked, to 1e-6 (the files hold 10 digits):
#   - AGAINST=finest: the finest ensemble's error is 0, a coarser one's is a q* (r - r_finest) / norm;
#   - AGAINST=extrapolation: the fitted order is 1 and each ensemble's error is a q* r / norm;
#   - a single run's error adds d / norm; FINEST_OUT holds the finest means; a missing run is named.
# norm = the largest |reference| of the group (errors.awk): probes P1 (q* = 100) and P2 (q* = -50):
# 100 for the extrapolation; the windows of layer BC at A (q* = 80, 40): 80.
set -euo pipefail
root=${1:?usage: accuracy_ensemble.sh SOURCE_DIR}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
a=0.5 d=1.0
declare -A qstar=([probe.P1.A]=100 [probe.P2.A]=-50 [window.BC_a.A]=80 [window.BC_b.A]=40 [mean.BC.A]=60)
runs=""
for n in 1000 4000 16000; do
  r_um=$(awk -v n="$n" 'BEGIN { printf "%.6g", 0.4 * sqrt(1000 / n) }')   # 0.4, 0.2, 0.1 um
  for s in 1 2; do
    name=tbc-rkc-n$n-t1e-3-s$s dir=out/seeds/$name
    mkdir -p "$dir"
    echo "{\"particles\": $n, \"mean_radius\": $(awk -v r="$r_um" 'BEGIN { print r * 1e-6 }'), \"seconds\": 1.5, \"peak_rss_mb\": 10}" > "$dir/pack.json"
    echo "{\"seconds\": $((n / 1000)), \"peak_rss_mb\": 20}" > "$dir/simulate.json"
    for k in "${!qstar[@]}"; do
      awk -v k="$k" -v q="${qstar[$k]}" -v a="$a" -v r="$r_um" -v d="$d" -v s="$s" \
        'BEGIN { printf "%s %.10g\n%s.count 10\n", k, q * (1 + a * r) + (s == 1 ? d : -d), k }'
    done > "$dir/measures.txt"
    runs="$runs $name"
  done
done
study=$root/pipelines/studies/accuracy
fail=0
check() {  # check LABEL GOT WANT
  if awk -v g="$2" -v w="$3" 'BEGIN { exit !(g - w < 1e-6 && w - g < 1e-6) }'; then echo "ok   $1: $2"
  else echo "FAIL $1: got $2, expected $3"; fail=1; fi
}
field() { awk -v n="$2" -v c="$3" '$2 == n { print $c }' "$1"; }   # FILE NAME COLUMN

RUNS=$runs REF_OUT=ref_finest.txt FINEST_OUT=finest.txt bash "$study/ensemble.sh" > finest_out.txt
# finest: r_finest = 0.1; the probes' norm is |q*_P1| (1 + a 0.1) = 105, the windows' 80 x 1.05 = 84
check "finest ensemble error" "$(field finest_out.txt ens-n16000 5)" 0
check "4k ensemble, probes" "$(field finest_out.txt ens-n4000 6)" "$(awk -v a=$a 'BEGIN { print 100 * a * 0.1 / 105 }')"
check "1k ensemble, windows" "$(field finest_out.txt ens-n1000 7)" "$(awk -v a=$a 'BEGIN { print 80 * a * 0.3 / 84 }')"
check "1k ensemble, layer mean" "$(field finest_out.txt ens-n1000 8)" "$(awk -v a=$a 'BEGIN { print 60 * a * 0.3 / 84 }')"
check "finest single run, probes" "$(field finest_out.txt tbc-rkc-n16000-t1e-3-s1 6)" "$(awk -v d=$d 'BEGIN { print d / 105 }')"
check "seeds of the 4k ensemble" "$(field finest_out.txt ens-n4000 4)" 2
check "seconds per run (pack + simulate)" "$(field finest_out.txt ens-n4000 9)" 5.5
check "finest means file" "$(awk '$2 == "probe.P1.A" { print $3 }' finest.txt)" 105

RUNS=$runs REF_OUT=ref_extra.txt AGAINST=extrapolation bash "$study/ensemble.sh" > extra_out.txt
check "extrapolated order" "$(awk '$1 == "order_errors" { print $2 }' ref_extra.txt)" 1
check "extrapolated probe P1" "$(awk '$1 == "ref" && $2 == "probe.P1.A" { print $3 }' ref_extra.txt)" 100
check "16k ensemble vs extrapolation, probes" "$(field extra_out.txt ens-n16000 6)" "$(awk -v a=$a 'BEGIN { print 100 * a * 0.1 / 100 }')"
check "1k ensemble vs extrapolation, windows" "$(field extra_out.txt ens-n1000 7)" "$(awk -v a=$a 'BEGIN { print 80 * a * 0.4 / 80 }')"

# a run without its measures is named, with a non-zero exit
rm out/seeds/tbc-rkc-n4000-t1e-3-s2/measures.txt
if RUNS=$runs REF_OUT=x.txt bash "$study/ensemble.sh" > /dev/null 2> err.txt; then echo "FAIL missing run accepted"; fail=1
elif grep -q "tbc-rkc-n4000-t1e-3-s2" err.txt; then echo "ok   missing run named: $(cat err.txt)"
else echo "FAIL missing run not named: $(cat err.txt)"; fail=1; fi
exit $fail
