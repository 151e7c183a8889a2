#!/usr/bin/env bash
# The accuracy study's table (issue 8): from out/runs.csv (gather.sh) the cheapest TBC-cell setting
# within 10 % ("quick look"), 2 % ("engineering") and 0.5 % ("reference") of the finest run, what each
# costs, and the measured convergence orders (least-squares slopes in log-log):
#   particle size  error against the mean radius, RKC runs at the tightest step tolerance
#   creep step     error_same_n (against the same packing at the tightest tolerance) against the step
#                  tolerance (the error asked of each creep step; the step count is listed beside: it is
#                  held up by the output times and the 25 degC ramp limit, so a mean step says little)
# Usage: recommend.sh runs.csv > table.md
set -euo pipefail
csv=${1:?usage: recommend.sh runs.csv}
awk -F, -v date="$(date -u +%Y-%m-%d)" -v host="$(nproc) cores, $(uname -m), $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null)" '
NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
{ for (i = 1; i <= NF; ++i) row[NR, i] = $i; rows = NR }
function f(r, name) { return row[r, c[name]] }
function fit(n, xs, ys,   i, mx, my, sxx, sxy) {   # slope of ys on xs (logs taken by the caller)
  if (n < 2) return "n/a"; mx = my = 0
  for (i = 1; i <= n; ++i) { mx += xs[i]; my += ys[i] } mx /= n; my /= n; sxx = sxy = 0
  for (i = 1; i <= n; ++i) { sxx += (xs[i] - mx) ^ 2; sxy += (xs[i] - mx) * (ys[i] - my) }
  return sxx > 0 ? sprintf("%.2f", sxy / sxx) : "n/a" }
END {
  for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell") {
    ref = f(r, "reference"); tight = ref; sub(/.*-t/, "", tight); refn = ref; sub(/.*-n/, "", refn); sub(/-t.*/, "", refn)
    if (f(r, "name") == ref) refrow = r }
  print "# Accuracy against time: recommended settings (TBC reference cell, full reference cycle)"
  print ""
  printf "Measured %s on %s; error against the finest run `%s` (the larger of the probe and interior layer-extreme errors at A and D, gather.sh/compare.awk); seconds = pack + simulate wall time.\n\n", date, host, ref
  split("error|error_means", meas, "|")
  split("the error of issue 8: probe sigma_xx at A, D (P1..P6) and the interior sigma_xx extremes of BC, TGO, TC at A, D|the layer means of sigma_xx (interior) at A, D: a smooth quantity, for comparison", mwords, "|")
  for (q = 1; q <= 2; ++q) {
    printf "By %s (column `%s`):\n\n", mwords[q], meas[q]
    print "| class | target | setting | error | seconds | peak memory |"
    print "|---|---|---|---|---|---|"
    split("quick look|engineering|reference", cls, "|"); split("0.10 0.02 0.005", tgt, " ")
    for (k = 1; k <= 3; ++k) {
      best = 0
      for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && r != refrow && f(r, meas[q]) + 0 <= tgt[k] + 0)
        if (!best || f(r, "seconds") + 0 < f(best, "seconds") + 0) best = r
      if (best) printf "| %s | %g %% | %s, %s discs, step tolerance %s | %.2g %% | %.0f s | %.0f MB |\n", cls[k], tgt[k] * 100,
          f(best, "route"), f(best, "particles"), f(best, "step_tolerance"), f(best, meas[q]) * 100, f(best, "seconds"), f(best, "peak_rss_mb")
      else if (refrow) printf "| %s | %g %% | none but the reference: %s, %s discs, step tolerance %s (its own error unmeasured) | - | %.0f s | %.0f MB |\n", cls[k], tgt[k] * 100,
          f(refrow, "route"), f(refrow, "particles"), f(refrow, "step_tolerance"), f(refrow, "seconds"), f(refrow, "peak_rss_mb")
    }
    print ""
  }
  # particle size: RKC at the tightest tolerance, not the reference
  n = 0; line = ""
  for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, "integrator") == "rkc" && f(r, "step_tolerance") == tight && r != refrow && f(r, "error") > 0) {
    ++n; xs[n] = log(f(r, "mean_radius_um")); ys[n] = log(f(r, "error")); ym[n] = log(f(r, "error_means") > 0 ? f(r, "error_means") : 1e-12)
    line = line sprintf("%s%s discs (r = %s um): %.2g %%", line == "" ? "" : "; ", f(r, "particles"), f(r, "mean_radius_um"), f(r, "error") * 100) }
  printf "Convergence in particle size (step tolerance %s, against %s discs): error ~ r^%s (layer means: r^%s); %s.\n\n", tight, refn, fit(n, xs, ys), fit(n, xs, ym), line
  # creep step: per packing, error_same_n against tolerance and against the mean step
  for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, "integrator") == "rkc" && f(r, "step_tolerance") != tight && f(r, "error_same_n") > 0) {
    p = f(r, "particles"); if (!(p in cnt)) plist[++np] = p
    m = ++cnt[p]; tx[p, m] = log(f(r, "step_tolerance")); ey[p, m] = log(f(r, "error_same_n"))
    words[p] = words[p] sprintf("%s%s: %.2g %% (%s steps)", words[p] == "" ? "" : ", ", f(r, "step_tolerance"), f(r, "error_same_n") * 100, f(r, "creep_steps")) }
  print "Convergence in the creep step (RKC; error against the same packing at step tolerance " tight "):"
  print ""
  print "| discs | error ~ tol^q, q | tolerance: error (creep steps) |"
  print "|---|---|---|"
  for (i = 1; i <= np; ++i) { p = plist[i]; delete a; delete e2
    for (m = 1; m <= cnt[p]; ++m) { a[m] = tx[p, m]; e2[m] = ey[p, m] }
    printf "| %s | %s | %s |\n", p, fit(cnt[p], a, e2), words[p] }
  print ""
  print "Theory checks (the same CSV): elastic_tension compares the explicit dynamic-relaxation route with the implicit one (the only case where both run: simulate refuses the explicit solver with effects on); the creep cases (effects_validation creep) run at its fixed 1,000 discs and step tolerance 1e-3 (it takes no options), so they add one point each, not a sweep."
  for (r = 2; r <= rows; ++r) if (f(r, "case") != "tbc_cell")
    printf "- %s, %s, %s discs: error %.3g %%, %.3g s, %.0f MB\n", f(r, "case"), f(r, "route"), f(r, "particles"), f(r, "error") * 100, f(r, "seconds"), f(r, "peak_rss_mb")
}' "$csv"
