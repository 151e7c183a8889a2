#!/usr/bin/env bash
# The accuracy study's table (issue 8): from out/runs.csv (gather.sh) and out/reference.txt
# (errors.awk) the cheapest TBC-cell setting within 10 % ("quick look"), 2 % ("design") and
# 0.5 % ("reference") of the converged values, what each costs, the measured convergence orders,
# the creep sweep against theory and the explicit route beside the implicit one.
#   error        max over the probes P1..P6 (sigma_xx, the main job's probe values) and the fixed windows
#                (sigma_xx over 2 x 2 um boxes of one layer where the interior extremes sit) at A and
#                D, against the Richardson extrapolation in the particle radius (errors.awk). Not the
#                per-layer extremes: the max of a noisy per-particle field grows with the particle
#                count and has no converged value (Makefile head).
#   orders       particle size: p of the extrapolation (q = q* + c r^p, least squares over all
#                probes and windows with one p), and the slope of error_size against r (log-log least
#                squares over the sizes); creep step: slope of error_same_n (against the same packing
#                at the tightest tolerance) against the step tolerance, per packing.
# Usage: recommend.sh runs.csv [reference.txt] > table.md
set -euo pipefail
csv=${1:?usage: recommend.sh runs.csv [reference.txt]}
ref=${2:-$(dirname "$csv")/reference.txt}
awk -F, -v date="$(date -u +%Y-%m-%d)" -v host="$(nproc --all) cores, $(uname -m), $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null)" \
    -v REF="$ref" '
function f(r, name) { return row[r, c[name]] }
function fit(n, xs, ys,   i, mx, my, sxx, sxy) {   # slope of ys on xs (logs taken by the caller)
  if (n < 2) return "n/a"; mx = my = 0
  for (i = 1; i <= n; ++i) { mx += xs[i]; my += ys[i] } mx /= n; my /= n; sxx = sxy = 0
  for (i = 1; i <= n; ++i) { sxx += (xs[i] - mx) ^ 2; sxy += (xs[i] - mx) * (ys[i] - my) }
  return sxx > 0 ? sprintf("%.2f", sxy / sxx) : "n/a" }
function pct(x) { return x == "" ? "-" : sprintf("%.2g %%", x * 100) }
function setting(r) { return sprintf("%s, %s discs, step tolerance %s", f(r, "route"), f(r, "particles"), f(r, "step_tolerance")) }
BEGIN { while ((getline line < REF) > 0) { split(line, w, " "); if (w[1] != "ref") { k = w[1]; sub(/^[^ ]+ /, "", line); info[k] = line } } }
NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
{ for (i = 1; i <= NF; ++i) row[NR, i] = $i; rows = NR }
END {
  unc = info["uncertainty"]
  print "# Accuracy against time: recommended settings (TBC reference cell, full reference cycle)"
  print ""
  printf "Measured %s on %s; seconds = pack + simulate wall time (upper bounds: runs side by side under make -j2 on a shared machine).\n\n", date, host
  if (info["extrapolated"] == 1) {
    printf "Error: the larger of the probe and window errors at A and D (gather.sh, errors.awk) against the converged values, extrapolated from the RKC runs at step tolerance %s with %s discs: q = q* + c r^p, one p = %s for all probes and windows (least squares; layer means: p = %s).", info["tolerance"], info["sizes"], info["order_errors"], info["order_means"]
    if (info["dropped"] != "-") printf " Left out of the fit: %s discs (a probe or window there holds fewer than %s particles).", info["dropped"], info["min_count"]
    if (info["order_at_bound"] == 1) printf " The order sits at the bound of its search (%s): the values scatter more than they converge.", info["order_bounds"]
    if (unc != "n/a") printf " The reference'"'"'s own uncertainty is %.2g %% (in the error'"'"'s normalisation): the largest scatter of the fitted runs'"'"' values about the fitted curves (%.2g %%: packing noise, each size is another random packing)%s; errors below it are not resolved.", unc * 100, info["scatter"] * 100, info["order_errors_finest3"] != "n/a" ? sprintf(", or the change of the converged values when only the finest 3 sizes are fitted (p = %s), whichever is larger", info["order_errors_finest3"]) : ""
    print "\n"
  } else if (info["reference_file"] != "") {
    ref_head = ""; if ((getline ref_head < info["reference_file"]) > 0) sub(/^# */, "", ref_head)
    printf "Error: against a given reference, %s (%s; make REFERENCE=...): not extrapolated, so its own size error is unknown.\n\n", info["reference_file"], ref_head
  } else printf "Error: against the finest run %s (fewer than 3 particle counts: not extrapolated, so the finest run'"'"'s own size error is unknown and its error is 0 by construction).\n\n", info["finest"]
  split("error|error_means", meas, "|")
  split("probe sigma_xx at A, D (P1..P6, the probe values of the main job) and the window means of sigma_xx (fixed 2 x 2 um boxes where the interior extremes sit)|the interior layer means of sigma_xx at A, D: a smoother quantity, for comparison", mwords, "|")
  for (q = 1; q <= 2; ++q) {
    printf "By %s (column `%s`):\n\n", mwords[q], meas[q]
    print "| class | target | setting | error | seconds | peak memory |"
    print "|---|---|---|---|---|---|"
    split("quick look|design|reference", cls, "|"); split("0.10 0.02 0.005", tgt, " ")
    bestall = 0
    for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, meas[q]) != "" && (!bestall || f(r, meas[q]) + 0 < f(bestall, meas[q]) + 0)) bestall = r
    for (k = 1; k <= 3; ++k) {
      best = 0
      for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, meas[q]) != "" && f(r, meas[q]) + 0 <= tgt[k] + 0)
        if (!best || f(r, "seconds") + 0 < f(best, "seconds") + 0) best = r
      note = (unc != "n/a" && unc + 0 > tgt[k] + 0 && q == 1) ? sprintf(" (target below the reference'"'"'s uncertainty %.2g %%)", unc * 100) : ""
      if (best) printf "| %s | %g %% | %s%s | %s | %.0f s | %.0f MB |\n", cls[k], tgt[k] * 100, setting(best), note, pct(f(best, meas[q])), f(best, "seconds"), f(best, "peak_rss_mb")
      else printf "| %s | %g %% | **none of the runs reaches it**%s; the lowest error: %s | %s | %.0f s | %.0f MB |\n", cls[k], tgt[k] * 100,
          (q == 1 && unc != "n/a" && unc + 0 > tgt[k] + 0) ? sprintf(" (nor could this sweep show it: the target is below the reference'"'"'s uncertainty, %.2g %%)", unc * 100) : "",
          setting(bestall), pct(f(bestall, meas[q])), f(bestall, "seconds"), f(bestall, "peak_rss_mb")
    }
    print ""
  }
  # particle size: error_size against r, RKC at the tightest tolerance
  n = 0; line = ""
  for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, "integrator") == "rkc" && f(r, "step_tolerance") == info["tolerance"] && f(r, "error_size") > 0) {
    ++n; xs[n] = log(f(r, "mean_radius_um")); ys[n] = log(f(r, "error_size")); ym[n] = log(f(r, "error_means") > 0 ? f(r, "error_means") : 1e-12)
    line = line sprintf("%s%s discs (r = %s um): %s (means %s; probe/window min. particles %s/%s)", line == "" ? "" : "; ", f(r, "particles"), f(r, "mean_radius_um"), pct(f(r, "error_size")), pct(f(r, "error_means")), f(r, "probe_min_count"), f(r, "window_min_count")) }
  printf "Convergence in particle size (RKC, step tolerance %s): extrapolation order p = %s (layer means %s); the size error itself falls as r^%s (layer means r^%s; log-log least squares over the sizes): %s.\n\n", info["tolerance"], info["order_errors"], info["order_means"], fit(n, xs, ys), fit(n, xs, ym), line
  # creep step: per packing, error_same_n against tolerance
  for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, "integrator") == "rkc" && f(r, "step_tolerance") != info["tolerance"] && f(r, "error_same_n") > 0) {
    p = f(r, "particles"); if (!(p in cnt)) plist[++np] = p
    m = ++cnt[p]; tx[p, m] = log(f(r, "step_tolerance")); ey[p, m] = log(f(r, "error_same_n"))
    words[p] = words[p] sprintf("%s%s: %s (%s steps, %.0f s)", words[p] == "" ? "" : ", ", f(r, "step_tolerance"), pct(f(r, "error_same_n")), f(r, "creep_steps"), f(r, "seconds")) }
  print "Convergence in the creep step (RKC; error against the same packing at step tolerance " info["tolerance"] ", fitted error ~ tol^q by log-log least squares):"
  print ""
  print "| discs | q | tolerance: error (creep steps, seconds) |"
  print "|---|---|---|"
  for (i = 1; i <= np; ++i) { p = plist[i]; delete a; delete e2
    for (m = 1; m <= cnt[p]; ++m) { a[m] = tx[p, m]; e2[m] = ey[p, m] }
    printf "| %s | %s | %s |\n", p, fit(cnt[p], a, e2), words[p] }
  print ""
  # Heun against RKC at the same packing and tolerance
  hl = ""
  for (r = 2; r <= rows; ++r) if (f(r, "case") == "tbc_cell" && f(r, "integrator") == "heun")
    for (s = 2; s <= rows; ++s) if (f(s, "case") == "tbc_cell" && f(s, "integrator") == "rkc" && f(s, "particles") == f(r, "particles") && f(s, "step_tolerance") == f(r, "step_tolerance"))
      hl = hl sprintf("%s%s discs at %s: %s in %.0f s (%s steps) against RKC %s in %.0f s", hl == "" ? "" : "; ", f(r, "particles"), f(r, "step_tolerance"), pct(f(r, "error")), f(r, "seconds"), f(r, "creep_steps"), pct(f(s, "error")), f(s, "seconds"))
  if (hl != "") printf "Heun'"'"'s integrator (route implicit-heun): %s.\n\n", hl
  # creep sweep against theory
  nc = 0
  for (r = 2; r <= rows; ++r) if (f(r, "reference") == "theory" && f(r, "route") != "explicit" && f(r, "name") !~ /-o[0-9]+$/) {
    k = f(r, "case"); if (!(k in seenc)) { seenc[k] = 1; cl[++nc] = k }
    N = f(r, "particles"); t = f(r, "step_tolerance")
    if (!((k, N) in seenn)) { seenn[k, N] = 1; nl[k, ++nn[k]] = N }
    if (!(t in seent)) { seent[t] = 1; tl[++nt] = t }
    cell[k, N, t] = sprintf("%s (%.1f s)", pct(f(r, "error")), f(r, "seconds")); ce[k, N, t] = f(r, "error") }
  if (nc) {
    for (i = 1; i <= nt; ++i) for (j = i + 1; j <= nt; ++j) if (tl[j] + 0 > tl[i] + 0) { x = tl[i]; tl[i] = tl[j]; tl[j] = x }
    for (i = 1; i <= nc; ++i) { k = cl[i]; for (j = 1; j <= nn[k]; ++j) for (m = j + 1; m <= nn[k]; ++m) if (nl[k, m] + 0 < nl[k, j] + 0) { x = nl[k, j]; nl[k, j] = nl[k, m]; nl[k, m] = x } }
    print "Creep cases against theory (effects_validation study, implicit route, RKC; error: max relative error of the gauge creep strain over the history; seconds: the whole call):"
    print ""
    hdr = "| case | discs |"; sep = "|---|---|"
    for (i = 1; i <= nt; ++i) { hdr = hdr " tol " tl[i] " |"; sep = sep "---|" }
    print hdr " error ~ tol^q (step part) | error ~ r^p (size, at tol " tl[nt] ") |"; print sep "---|---|"
    for (i = 1; i <= nc; ++i) { k = cl[i]
      for (j = 1; j <= nn[k]; ++j) { N = nl[k, j]; o = "| " k " | " N " |"
        for (m = 1; m <= nt; ++m) o = o " " ((k, N, tl[m]) in cell ? cell[k, N, tl[m]] : "-") " |"
        # the step part of the error: |e(tol) - e(tightest)|, fitted against tol
        tt = tl[nt]; q = 0; delete a; delete e2
        for (m = 1; m < nt; ++m) if ((k, N, tl[m]) in ce && (k, N, tt) in ce) { d = ce[k, N, tl[m]] - ce[k, N, tt]; if (d < 0) d = -d
          if (d > 0) { ++q; a[q] = log(tl[m]); e2[q] = log(d) } }
        so = ""
        if (j == 1) { q2 = 0; delete a2; delete e3   # r ~ N^(-1/2): the slope against log r
          for (m = 1; m <= nn[k]; ++m) if ((k, nl[k, m], tl[nt]) in ce && ce[k, nl[k, m], tl[nt]] > 0 && nn[k] >= 3 || ((k, nl[k, m], tl[nt]) in ce && nl[k, m] + 0 >= 250)) {
            ++q2; a2[q2] = -0.5 * log(nl[k, m]); e3[q2] = log(ce[k, nl[k, m], tl[nt]]) }
          so = fit(q2, a2, e3) }
        print o " " fit(q, a, e2) " | " so " |" } }
    print ""
    print "(The error against theory is mostly the lattice'"'"'s own discretisation error, which the step does not reduce: it hardly moves from tolerance 1e-2 to 1e-4, and falls with the particle count instead. q fits |error(tol) - error(tightest)| against tol, a proxy of the step part, on differences of 0.01-1 %; p fits the error at the tightest tolerance against the mean radius r ~ N^-1/2 over the sweep'"'"'s sizes (from 250 discs), by log-log least squares.)"
    print ""
  }
  # explicit route beside the implicit one
  xl = 0
  for (r = 2; r <= rows; ++r) if (f(r, "route") == "explicit") {
    if (!xl++) { print "Explicit route (dynamic relaxation of every increment) against the implicit one on the same problem:"; print ""
      print "| case | discs | step tolerance | relaxation residual | error explicit | seconds explicit | relaxation steps | error implicit | seconds implicit | explicit - implicit error |"; print "|---|---|---|---|---|---|---|---|---|---|" }
    im = 0
    # the implicit twin: same case, packing, step tolerance (and output times: the name'"'"'s -oK)
    for (s = 2; s <= rows; ++s) if (f(s, "case") == f(r, "case") && f(s, "particles") == f(r, "particles") && f(s, "route") ~ /^implicit/ && f(s, "step_tolerance") == f(r, "step_tolerance") && (f(s, "route") == "implicit" || f(s, "integrator") == f(r, "integrator"))) {
      o1 = f(r, "name"); o2 = f(s, "name"); sub(/.*-o/, "", o1); sub(/.*-o/, "", o2)
      if (f(r, "name") !~ /-o[0-9]+$/ || o1 == o2) im = s }
    printf "| %s | %s | %s | %s | %s | %.3g s | %s | %s | %s | %s |\n", f(r, "case"), f(r, "particles"), f(r, "step_tolerance") == "" ? "-" : f(r, "step_tolerance"), f(r, "relaxation_tolerance"), pct(f(r, "error")), f(r, "seconds"), f(r, "relaxation_steps"),
      im ? pct(f(im, "error")) : "-", im ? sprintf("%.3g s", f(im, "seconds")) : "-", im ? sprintf("%+.2g %%", (f(r, "error") - f(im, "error")) * 100) : "-" }
  if (xl) print ""
}' "$csv"
