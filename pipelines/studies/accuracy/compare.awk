# Error of one TBC run against a reference run: awk -f compare.awk REF/flat.txt RUN/flat.txt
# (flat.txt: report.json flattened by flatten_json.awk). Prints three relative errors:
#   probes  max over P1..P6 and the cycle points A, D of |sxx - sxx_ref| / max_P |sxx_ref| at that point
#           (a probe null in either run, e.g. P5/P6 turned to oxide at D, is left out)
#   layers  max over BC, TGO, TC and A, D of |e - e_ref| / max(|min_ref|, |max_ref|) for the interior
#           sigma_xx extremes e (min and max; away from the constrained edges) of the layer at that point
#   means   the same for the layer means of sigma_xx (interior), normalised the same way
# Points: POINTS (default "A D"; A = end of heating, D = back at 25 degC: B and C are relaxed to ~0).
BEGIN { if (POINTS == "") POINTS = "A D"; np = split(POINTS, pts, " ") }
FNR == 1 { ++file }
{ v[file, $1] = $2 }
function num(s) { return s != "" && s != "null" }
function abs(x) { return x < 0 ? -x : x }
END {
  ep = el = em = 0
  for (i = 1; i <= np; ++i) {
    p = pts[i]; norm = 0
    for (k = 1; k <= 6; ++k) { key = "probes.P" k "." p ".sigma_xx"; if (num(v[1, key]) && abs(v[1, key]) > norm) norm = abs(v[1, key]) }
    for (k = 1; k <= 6; ++k) {
      key = "probes.P" k "." p ".sigma_xx"
      if (norm > 0 && num(v[1, key]) && num(v[2, key])) { ++nc; e = abs(v[2, key] - v[1, key]) / norm; if (e > ep) ep = e }
    }
    split("BC TGO TC", layers, " ")
    for (l = 1; l <= 3; ++l) {
      base = "layers." layers[l] "." p ".interior.sigma_xx_"
      if (!num(v[1, base "min"]) || !num(v[1, base "max"])) continue
      norm = abs(v[1, base "min"]); if (abs(v[1, base "max"]) > norm) norm = abs(v[1, base "max"])
      if (norm == 0) continue
      split("min max", ends, " ")
      for (s = 1; s <= 2; ++s) if (num(v[2, base ends[s]])) { e = abs(v[2, base ends[s]] - v[1, base ends[s]]) / norm; if (e > el) el = e }
      if (num(v[2, base "mean"]) && num(v[1, base "mean"])) { e = abs(v[2, base "mean"] - v[1, base "mean"]) / norm; if (e > em) em = e }
    }
  }
  printf "%.6g %.6g %.6g %d\n", ep, el, em, nc
}
