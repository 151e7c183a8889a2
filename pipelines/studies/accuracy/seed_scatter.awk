# Packing scatter of the TBC cell's measures (issue 8): the same cell, size and step tolerance on
# several packing seeds. Usage (Makefile target seeds): awk -f seed_scatter.awk MANIFEST LONG
# MANIFEST: "name particles seed" per run; LONG: "name key value" (measures.txt lines).
# For each particle count and each probe / window value (at the cycle points of measure.sh): the mean
# and the sample standard deviation over the seeds, normalised as errors.awk normalises errors
# (probes by the largest |mean| of the probes at that point, windows by the largest |mean| of the
# windows of the same layer at that point). The largest normalised deviation is the packing
# scatter of one run at that size: a bound below which no single-packing error can be resolved.
function abs(x) { return x < 0 ? -x : x }
function scale_key(k,   a, b) { split(k, a, "."); if (a[1] == "probe") return "probe." a[3]; split(a[2], b, "_"); return "window." b[1] "." a[3] }
FNR == NR { n[$1] = $2; sd[$1] = $3; next }
$2 ~ /\.count$/ || $2 ~ /^mean\./ { next }
($1 in n) { N = n[$1]; k = $2; v = $3 + 0; sum[N, k] += v; sq[N, k] += v * v; cnt[N, k]++; keys[k] = 1; sizes[N] = 1; seeds[N, sd[$1]] = 1 }
END {
  for (N in sizes) {
    ns = 0; for (s in seeds) { split(s, a, SUBSEP); if (a[1] == N) ++ns }
    for (k in keys) if (cnt[N, k] > 1) { m[k] = sum[N, k] / cnt[N, k]; sc = scale_key(k); if (abs(m[k]) > big[sc]) big[sc] = abs(m[k]) }
    worst = 0; wk = ""; tot = 0; nk = 0
    for (k in keys) if (cnt[N, k] > 1) {
      c = cnt[N, k]; var = (sq[N, k] - c * m[k] * m[k]) / (c - 1); if (var < 0) var = 0
      r = sqrt(var) / big[scale_key(k)]; tot += r; ++nk
      if (r > worst) { worst = r; wk = k }
    }
    printf "particles %s seeds %d scatter_max %.4g scatter_mean %.4g worst %s\n", N, ns, worst, nk ? tot / nk : 0, wk
    delete m; delete big
  }
}
