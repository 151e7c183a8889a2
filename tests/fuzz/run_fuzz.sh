#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS from a copy of its seed corpus; fails on any crash,
# sanitizer report, leak or timeout, and prints the input that caused it (base64) so that it can
# be added to the seed corpus as a regression input.
set -u
target=$1 seeds=$2 seconds=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus"
cp -r "$seeds"/. "$work/corpus"/ 2>/dev/null || true
cd "$work"
"$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 corpus
rc=$?
for f in crash-* leak-* timeout-* oom-*; do
  [ -e "$f" ] || continue
  echo "fuzz: failing input $f (base64):"
  base64 "$f"
done
exit $rc
