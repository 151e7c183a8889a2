#!/usr/bin/env bash
# One bad-input case: TOOL must exit non-zero, print EXPECTED on stderr, write nothing (no file or
# folder left besides the inputs) and leave every input byte-identical (checksums before/after).
# Usage: run_case.sh TOOL INPUTS_DIR EXPECTED "ARGS..." ["SETUP"]
#   ARGS split on spaces; run in a scratch dir holding copies of INPUTS_DIR, so that any file the
#   tool leaves behind is seen. SETUP (optional) is a shell command run there first, to make what
#   a plain copy cannot: links to inputs, a FIFO, a folder, a foreign file in a spool folder.
set -u
tool=$1 inputs=$2 expected=${3//<semicolon>/;} args=${4//<semicolon>/;} setup=${5:-}
setup=${setup//<semicolon>/;}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp -r "$inputs"/. "$scratch"/
cd "$scratch"
if [ -n "$setup" ] && ! bash -c "$setup"; then echo "FAIL: setup failed: $setup"; exit 1; fi
# Every entry (files, folders, links, FIFOs), and the contents of the regular files.
snapshot() { find . -mindepth 1 ! -name stdout.txt ! -name stderr.txt | sort; find . -type f ! -name stdout.txt ! -name stderr.txt -exec md5sum {} + | sort -k2; }
before=$(snapshot)
# A tool that blocks (on a FIFO, say) fails the case instead of hanging the suite (RUN_CASE_TIMEOUT s).
# shellcheck disable=SC2086
timeout ${RUN_CASE_TIMEOUT:-60} "$tool" $args >stdout.txt 2>stderr.txt </dev/null
rc=$?
after=$(snapshot)
fail=0
if [ "$rc" -eq 0 ]; then echo "FAIL: exit code 0, expected non-zero"; fail=1; fi
if [ "$rc" -eq 124 ]; then echo "FAIL: still running after ${RUN_CASE_TIMEOUT:-60} s"; fail=1; fi
if ! grep -qF -- "$expected" stderr.txt; then echo "FAIL: stderr lacks: $expected"; fail=1; fi
if [ "$before" != "$after" ]; then
  echo "FAIL: files left behind or inputs changed (< before, > after):"
  diff <(echo "$before") <(echo "$after")
  fail=1
fi
echo "--- stderr (exit $rc):"; cat stderr.txt
exit $fail
