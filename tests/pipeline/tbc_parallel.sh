#!/usr/bin/env bash
# pipelines/tbc under make -j (issue 19): the reduced reference cell made from clean with -j1 and
# -j4 gives the same files, the same report.json values (timings, paths and names aside) and a
# byte-identical results.h5; a second make of each runs nothing (`make -q` exits 0 and make says
# "Nothing to be done"); every map has its own log.
#   tbc_parallel.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src=$1 bin=$2
tbc=$src/pipelines/tbc
mkdir -p "$tbc/out"  # out/ is not in a fresh clone (git ignores it)
vars=(BIN="$bin" PARTICLES=1500 DWELL=600 HEAT_FRAMES=5 DWELL_FRAMES=4)
strip='del(.run.name, .source, .title, .stages) | walk(if type == "object" then with_entries(select(.key | test("seconds|rss") | not)) else . end)'
fail() { echo "tbc_parallel: $*"; exit 1; }
for j in 1 4; do
  out=ctest-parallel-j$j dir=$tbc/out/ctest-parallel-j$j
  rm -rf "$dir" "$dir.log"
  make -s -j$j -C "$tbc" reference-cell "${vars[@]}" OUT=$out > "$dir.log" 2>&1 || { tail -40 "$dir.log"; exit 1; }
  make -q -C "$tbc" reference-cell "${vars[@]}" OUT=$out || fail "-j$j: a second make would run a recipe"
  again=$(make -j$j -C "$tbc" --no-print-directory reference-cell "${vars[@]}" OUT=$out 2>&1)
  [[ $again == "make: Nothing to be done for 'reference-cell'." ]] || fail "-j$j: second make: $again"
  for p in A B C D; do
    [[ -s $dir/sxx_$p.png && -f $dir/log.post-map-$p && -f $dir/log.post-map-${p}_tc ]] || fail "-j$j: map $p or its log missing"
  done
done
a=$tbc/out/ctest-parallel-j1 b=$tbc/out/ctest-parallel-j4
diff <(cd "$a" && find . -type f | sort) <(cd "$b" && find . -type f | sort) || fail "-j1 and -j4 made different files"
diff <(jq -S "$strip" "$a/report.json") <(jq -S "$strip" "$b/report.json") || fail "report.json differs between -j1 and -j4"
cmp "$a/results.h5" "$b/results.h5" || fail "results.h5 differs between -j1 and -j4"
echo "pipelines/tbc reference-cell -j1 / -j4: $(cd "$a" && find . -type f | wc -l) files, $(jq "$strip | [paths(scalars)] | length" "$a/report.json") report values equal; second make: nothing to be done"
rm -rf "$a" "$b" "$a.log" "$b.log"
