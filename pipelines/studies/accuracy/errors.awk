# Errors of the TBC runs of the accuracy study (issue 8) against the converged values, estimated by
# Richardson extrapolation in the particle radius. Usage (gather.sh):
#   awk -v REF_OUT=out/reference.txt -f errors.awk MANIFEST LONG
# MANIFEST: "name integrator particles mean_radius_um step_tolerance" per run; LONG: "name key value"
# (each run's measures.txt, measure.sh: probe.P.X, window.W.X, mean.L.X and their .count).
#
# The reference: the RKC runs at the tightest step tolerance (or at FIT_TOL when given), one per particle count (3 or more;
# the coarsest are left out while a probe or window of theirs holds fewer than MINC = 5 particles
# and 3 sizes remain: single-particle values are not in the asymptotic range). Every quantity q
# (probe, window, layer mean) is fitted as q(r) = q* + c_q r^p over those runs, by least squares
# with one order p common to a group of quantities (probes and windows: the error's; layer means:
# their own p), p by a grid search over PMIN..PMAX (default 0.5..2, step 0.01) of the residual
# normalised by each quantity's scale; q* is then the extrapolated value. The bounds: the
# per-particle noise left in a probe or window falls as r (its particle count as 1/r^2) and the
# discretisation error of a smooth field as r..r^2; unbounded, the least squares on noisy values
# picks p -> large (the coarsest run alone "converging", the finer ones averaged), measured on the
# 1k/4k/45k runs. An order at a bound is flagged in REF_OUT (order_at_bound 1).
# The reference's uncertainty (REF_OUT "uncertainty"): the largest scatter of the fitted runs'
# values about their fitted curves (REF_OUT "scatter"; each size is another random packing, so this
# is packing noise the model cannot remove), or, with 4 or more fitted sizes, the largest change of
# a q* when only the finest 3 are fitted, whichever is larger. With fewer than 3 sizes the finest
# run is the reference (REF_OUT "extrapolated 0") and its size error is unknown.
# REF_IN (optional): a file of "ref key value" lines to use as the reference instead (the mean of
# the finest seed ensemble, ensemble.sh); then nothing is extrapolated (REF_OUT "extrapolated 0",
# "reference_file").
# Errors (relative): probes: max over P, X of |q - q*| / max_P |q*_P,X|; windows: max over W, X of
# |q - q*| / (max over the windows of W's layer at X of |q*|); means: the same for the layer means,
# normalised as the windows of the layer. error = max(probes, windows). Per run: "name error
# error_probes error_windows error_means error_same_n error_size compared probe_min_count
# window_min_count worst": error_same_n against the same packing at the tightest tolerance (the step error
# alone), error_size of that tightest run against q* (the size error alone), compared = quantities
# compared, *_min_count = the fewest particles behind a probe / window value of the run, worst = the
# quantity of the largest error; then "probes_A probes_D windows_A windows_D": the probe and window
# errors at the cycle points A and D alone ("-" where none is compared).
function abs(x) { return x < 0 ? -x : x }
function g6(arr, x) { return (x in arr) ? sprintf("%.6g", arr[x]) : "-" }
function group(k) { return k ~ /^mean\./ ? "mean" : "err" }
function layer_of(k,   a, b) { split(k, a, "."); split(a[2], b, "_"); return b[1] }   # window.BC_valley.A -> BC
function point_of(k,   a) { split(k, a, "."); return a[3] }
# fit of group g over the runs fr[1..nf] (sorted coarse to fine), p by grid; sets qs[k] (and pbest)
function fit(g, nf, fr,   p, bestp, best, res, k, i, x, y, sx, sy, sxx, sxy, m, b, a, w) {
  best = -1
  for (p = PMIN; p <= PMAX + 1e-9; p += 0.01) {
    res = 0
    for (k in Q) if (group(k) == g && usable[k]) {
      sx = sy = sxx = sxy = 0
      for (i = 1; i <= nf; ++i) { x = rad[fr[i]] ^ p; y = val[fr[i], k]; sx += x; sy += y; sxx += x * x; sxy += x * y }
      m = nf * sxx - sx * sx; if (m == 0) continue
      b = (nf * sxy - sx * sy) / m; a = (sy - b * sx) / nf
      w = scale[k] > 0 ? scale[k] : 1
      for (i = 1; i <= nf; ++i) res += ((val[fr[i], k] - a - b * rad[fr[i]] ^ p) / w) ^ 2
    }
    if (best < 0 || res < best) { best = res; bestp = p }
  }
  for (k in Q) if (group(k) == g && usable[k]) {
    sx = sy = sxx = sxy = 0
    for (i = 1; i <= nf; ++i) { x = rad[fr[i]] ^ bestp; y = val[fr[i], k]; sx += x; sy += y; sxx += x * x; sxy += x * y }
    m = nf * sxx - sx * sx
    b = m == 0 ? 0 : (nf * sxy - sx * sy) / m; qs[k] = (sy - b * sx) / nf; cs[k] = b
  }
  return bestp
}
function norm_of(k, ref,   n, j) {   # normalisation of quantity k by the values ref[]
  if (k ~ /^probe\./) return pnorm[point_of(k)]
  return wnorm[layer_of(k), point_of(k)]
}
function set_norms(ref,   k, x, l) {
  delete pnorm; delete wnorm
  for (k in ref) {
    x = point_of(k)
    if (k ~ /^probe\./ && abs(ref[k]) > pnorm[x]) pnorm[x] = abs(ref[k])
    if (k ~ /^window\./ && abs(ref[k]) > wnorm[layer_of(k), x]) wnorm[layer_of(k), x] = abs(ref[k])
  }
}
# errors of run a against values ref[] (keys present in both); sets e_p, e_w, e_m, ncmp
function compare(a, ref,   k, n, e) {
  e_p = e_w = e_m = 0; ncmp = 0; worst = "-"; ew_ = 0; delete e_px; delete e_wx
  for (k in ref) if ((a, k) in val) {
    n = norm_of(k); if (!(n > 0)) continue
    e = abs(val[a, k] - ref[k]) / n; ++ncmp
    if (k ~ /^probe\./ && e > e_px[point_of(k)]) e_px[point_of(k)] = e
    if (k ~ /^window\./ && e > e_wx[point_of(k)]) e_wx[point_of(k)] = e
    if (k !~ /^mean\./ && e > ew_) { ew_ = e; worst = k }
    if (k ~ /^probe\./ && e > e_p) e_p = e
    if (k ~ /^window\./ && e > e_w) e_w = e
    if (k ~ /^mean\./ && e > e_m) e_m = e
  }
}
BEGIN { if (PMIN == "") PMIN = 0.5; if (PMAX == "") PMAX = 2; if (MINC == "") MINC = 5 }
FNR == 1 { ++file }
file == 1 { name[++nr] = $1; integ[$1] = $2; parts[$1] = $3; rad[$1] = $4; tol[$1] = $5; next }
file == 2 {
  if ($2 ~ /\.count$/) { k = $2; sub(/\.count$/, "", k); cnt[$1, k] = $3; next }
  val[$1, $2] = $3; Q[$2] = 1
}
END {
  tight = ""
  for (i = 1; i <= nr; ++i) if (integ[name[i]] == "rkc" && (tight == "" || tol[name[i]] + 0 < tight + 0)) tight = tol[name[i]]
  if (FIT_TOL != "") {   # the fit's step tolerance given (e.g. the main job's, where only it reaches the finest size)
    for (i = 1; i <= nr; ++i) if (integ[name[i]] == "rkc" && tol[name[i]] + 0 == FIT_TOL + 0) tight = tol[name[i]]
    if (tight + 0 != FIT_TOL + 0) { print "errors.awk: FIT_TOL=" FIT_TOL ": no RKC run at that step tolerance" > "/dev/stderr"; exit 2 }
  }
  nf = 0
  for (i = 1; i <= nr; ++i) if (integ[name[i]] == "rkc" && tol[name[i]] + 0 == tight + 0) fr[++nf] = name[i]
  for (i = 1; i <= nf; ++i) for (j = i + 1; j <= nf; ++j) if (rad[fr[j]] + 0 > rad[fr[i]] + 0) { t = fr[i]; fr[i] = fr[j]; fr[j] = t }
  finest = fr[nf]
  # the fit's runs: the coarsest dropped while a probe or window of it holds fewer than MINC
  # particles and 3 sizes remain (pre-asymptotic: its values are single particles). Only the
  # quantities the finest run has count (the others cannot be in the reference: with oxide growth
  # the top-coat probes P5, P6 lie in the oxide at D and hold no top-coat particle at 45k)
  for (i = 1; i <= nf; ++i) { mc[fr[i]] = ""
    for (k in Q) if ((fr[i], k) in cnt && (fr[i], k) in val && (finest, k) in val && k !~ /^mean\./ && (mc[fr[i]] == "" || cnt[fr[i], k] + 0 < mc[fr[i]] + 0)) mc[fr[i]] = cnt[fr[i], k] }
  lo = 1; while (nf - lo + 1 > 3 && mc[fr[lo]] != "" && mc[fr[lo]] + 0 < MINC) ++lo
  if (nf - lo + 1 == 3 && mc[fr[lo]] != "" && mc[fr[lo]] + 0 < MINC && nf >= 4) ++lo   # 3 left, the coarsest still unresolved
  nall = nf; for (i = 1; i <= nf; ++i) fa[i] = fr[i]
  nff = 0; for (i = lo; i <= nall; ++i) ff[++nff] = fr[i]
  dropped = ""; for (i = 1; i < lo; ++i) dropped = dropped (i > 1 ? " " : "") parts[fr[i]]
  for (k in Q) { usable[k] = 1; for (i = 1; i <= nff; ++i) if (!((ff[i], k) in val)) usable[k] = 0
    if (usable[k]) scale[k] = abs(val[finest, k]) }
  # the scale of a quantity: its group's largest magnitude at that point (layer) in the finest run
  for (k in Q) if (usable[k]) { x = point_of(k); g = k ~ /^probe\./ ? "P" : layer_of(k); if (scale[k] > gs[g, x]) gs[g, x] = scale[k] }
  for (k in Q) if (usable[k]) { x = point_of(k); g = k ~ /^probe\./ ? "P" : layer_of(k); scale[k] = gs[g, x] }
  if (REF_IN != "") {   # a given reference ("ref key value" lines, ensemble.sh), no extrapolation
    while ((getline line < REF_IN) > 0) { split(line, w, " "); if (w[1] == "ref" && (w[2] in Q)) ref[w[2]] = w[3] + 0 }
    close(REF_IN)
    p_err = p_mean = "n/a"; extrap = 0
  } else if (nff >= 3) {
    p_err = fit("err", nff, ff); p_mean = fit("mean", nff, ff)
    for (k in qs) { ref[k] = qs[k]; cref[k] = cs[k] }
    extrap = 1
  } else {
    for (k in Q) if ((finest, k) in val) ref[k] = val[finest, k]
    p_err = p_mean = "n/a"; extrap = 0
  }
  set_norms(ref)
  # uncertainty of the reference: the scatter of the fit's runs about the fitted curves (noise the
  # model q* + c r^p does not explain), and with 4 or more fit sizes the change of q* when the fit
  # uses the finest 3 alone; the larger of the two
  unc = "n/a"; p3 = "n/a"; scat = "n/a"
  if (extrap) {
    scat = 0
    for (k in ref) if (k !~ /^mean\./ && (k in cref)) { n = norm_of(k); if (!(n > 0)) continue
      for (i = 1; i <= nff; ++i) { e = abs(val[ff[i], k] - ref[k] - cref[k] * rad[ff[i]] ^ p_err) / n; if (e > scat) scat = e } }
    unc = scat
  }
  if (nff >= 4 && REF_IN == "") {
    for (i = 1; i <= 3; ++i) f3[i] = ff[nff - 3 + i]
    delete qs; p3 = fit("err", 3, f3)
    for (k in qs) { n = norm_of(k); if (n > 0 && abs(qs[k] - ref[k]) / n > unc) unc = abs(qs[k] - ref[k]) / n }
  }
  sizes = ""; for (i = 1; i <= nff; ++i) sizes = sizes (i > 1 ? " " : "") parts[ff[i]]
  if (REF_OUT != "") {
    atb = (extrap && (p_err <= PMIN + 1e-9 || p_err >= PMAX - 1e-9)) ? 1 : 0
    if (REF_IN != "") printf "reference_file %s\n", REF_IN > REF_OUT
    printf "extrapolated %d\nsizes %s\ntolerance %s\norder_errors %s\norder_means %s\norder_errors_finest3 %s\nuncertainty %s\nfinest %s\norder_bounds %s %s\norder_at_bound %d\nscatter %s\ndropped %s\nmin_count %s\n",
      extrap, sizes, tight, p_err, p_mean, p3, unc, finest, PMIN, PMAX, atb, scat, dropped == "" ? "-" : dropped, MINC > REF_OUT
    for (k in ref) printf "ref %s %.8g\n", k, ref[k] > REF_OUT
  }
  for (i = 1; i <= nr; ++i) {
    a = name[i]
    # size error alone: the same packing at the tightest tolerance against the reference
    same = ""; for (j = 1; j <= nf; ++j) if (parts[fr[j]] == parts[a]) same = fr[j]
    es = ""
    if (same != "") { compare(same, ref); es = sprintf("%.6g", e_p > e_w ? e_p : e_w) }
    esn = ""
    if (same != "") { delete sref; for (k in ref) if ((same, k) in val) sref[k] = val[same, k]
      compare(a, sref); esn = sprintf("%.6g", e_p > e_w ? e_p : e_w) }
    compare(a, ref)
    pm = wm = ""
    for (k in Q) if ((a, k) in cnt) {
      if (k ~ /^probe\./ && (pm == "" || cnt[a, k] + 0 < pm + 0)) pm = cnt[a, k]
      if (k ~ /^window\./ && (wm == "" || cnt[a, k] + 0 < wm + 0)) wm = cnt[a, k]
    }
    emax = e_p > e_w ? e_p : e_w
    printf "%s %.6g %.6g %.6g %.6g %s %s %d %s %s %s %s %s %s %s\n", a, emax, e_p, e_w, e_m, esn == "" ? "-" : esn, es == "" ? "-" : es, ncmp, pm == "" ? "-" : pm, wm == "" ? "-" : wm, worst,
      g6(e_px, "A"), g6(e_px, "D"), g6(e_wx, "A"), g6(e_wx, "D")
  }
}
