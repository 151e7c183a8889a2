#!/usr/bin/env bash
# Time and peak memory of the whole `pack` tool at several sizes, and the growth exponent
# (least-squares slope of log time against log N). Writes a JSON table (default bench/out/pack_scaling.json).
#   bench/pack_scaling.sh [OUT.json] [SIZES...]      e.g. bench/pack_scaling.sh out.json 10000 45000 200000 1000000
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${PACK:-$here/../build/bin/pack}
out=${1:-$here/out/pack_scaling.json}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10000 45000 200000 1000000)
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rows=()
for n in "${sizes[@]}"; do
  # Square domain, mean radius about 50 nm as in the reference cell.
  side=$(python3 -c "import math; print(math.sqrt($n*math.pi*5e-8**2*1.03/0.85))")
  "$bin" --width "$side" --height "$side" --particles "$n" --seed 1 -o "$tmp/p.h5" --summary "$tmp/s.json" -q
  rows+=("$(python3 -c "import json; d=json.load(open('$tmp/s.json')); print(json.dumps({k: d[k] for k in ['particles','bonds','seconds','peak_rss_mb','packing_fraction','coordination','max_overlap_ratio']}))")")
  echo "pack_scaling: $n particles done" >&2
done
printf '%s\n' "${rows[@]}" | python3 -c "
import json, math, sys, datetime, platform
rows = [json.loads(l) for l in sys.stdin]
xs = [math.log(r['particles']) for r in rows]; ys = [math.log(r['seconds']) for r in rows]
n = len(rows); mx = sum(xs)/n; my = sum(ys)/n
slope = sum((a-mx)*(b-my) for a, b in zip(xs, ys)) / max(1e-12, sum((a-mx)**2 for a in xs)) if n > 1 else float('nan')
print(json.dumps({'date': datetime.date.today().isoformat(), 'machine': platform.processor() or platform.machine(),
                  'runs': rows, 'time_growth_exponent': slope}, indent=2))" > "$out"
cat "$out"
