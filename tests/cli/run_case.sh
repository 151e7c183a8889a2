#!/usr/bin/env bash
# One case of a tool's command line, run in a scratch dir holding copies of INPUTS_DIR.
# MODE fails (a bad-input case, tests/cli/*.cases, the default): TOOL must exit non-zero, print
#   EXPECTED on stderr, write nothing (no file or folder left besides the inputs) and leave every
#   input byte-identical (checksums before/after).
# MODE warns (a warning case, tests/cli/*.warnings): TOOL must exit 0 and print EXPECTED on stderr
#   (with a leading '!': must not print the rest), and leave every input byte-identical; it may
#   write its outputs.
# Usage: run_case.sh TOOL INPUTS_DIR EXPECTED "ARGS..." ["SETUP"] [MODE]
#   ARGS split on spaces, so that any file the tool leaves behind is seen. SETUP (optional, may be
#   empty) is a shell command run there first, to make what a plain copy cannot: links to inputs,
#   a FIFO, a folder, a foreign file in a spool folder.
set -u
tool=$1 inputs=$2 expected=${3//<semicolon>/;} args=${4//<semicolon>/;} setup=${5:-} mode=${6:-fails}
case $mode in fails|warns) ;; *) echo "FAIL: unknown MODE '$mode' (fails or warns)"; exit 1 ;; esac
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
if [ "$rc" -eq 124 ]; then echo "FAIL: still running after ${RUN_CASE_TIMEOUT:-60} s"; fail=1
elif [ "$mode" = fails ] && [ "$rc" -eq 0 ]; then echo "FAIL: exit code 0, expected non-zero"; fail=1
elif [ "$mode" = warns ] && [ "$rc" -ne 0 ]; then echo "FAIL: exit code $rc, expected 0"; fail=1; fi
if [ "$mode" = warns ] && [ "${expected:0:1}" = '!' ]; then
  if grep -qF -- "${expected:1}" stderr.txt; then echo "FAIL: stderr holds: ${expected:1}"; fail=1; fi
elif ! grep -qF -- "$expected" stderr.txt; then echo "FAIL: stderr lacks: $expected"; fail=1; fi
if [ "$mode" = fails ] && [ "$before" != "$after" ]; then
  echo "FAIL: files left behind or inputs changed (< before, > after):"
  diff <(echo "$before") <(echo "$after")
  fail=1
fi
# A successful run adds its outputs; every entry there before must still be there, unchanged.
if [ "$mode" = warns ] && [ -n "$(comm -23 <(echo "$before" | sort) <(echo "$after" | sort))" ]; then
  echo "FAIL: inputs changed or removed (lines of before that after lacks):"
  comm -23 <(echo "$before" | sort) <(echo "$after" | sort)
  fail=1
fi
echo "--- stderr (exit $rc):"; cat stderr.txt
exit $fail
