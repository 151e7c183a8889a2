#!/usr/bin/env bash
# One bad-input case: TOOL must exit non-zero, print EXPECTED on stderr, and write no file.
# Usage: run_case.sh TOOL INPUTS_DIR EXPECTED "ARGS..."   (ARGS split on spaces; run in a scratch dir
# holding copies of INPUTS_DIR, so that any file the tool leaves behind is seen.)
set -u
tool=$1 inputs=$2 expected=${3//<semicolon>/;} args=${4//<semicolon>/;}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp -r "$inputs"/. "$scratch"/
before=$(cd "$scratch" && find . -type f | sort)
cd "$scratch"
# shellcheck disable=SC2086
"$tool" $args >stdout.txt 2>stderr.txt
rc=$?
after=$(find . -type f ! -name stdout.txt ! -name stderr.txt | sort)
fail=0
if [ "$rc" -eq 0 ]; then echo "FAIL: exit code 0, expected non-zero"; fail=1; fi
if ! grep -qF -- "$expected" stderr.txt; then echo "FAIL: stderr lacks: $expected"; fail=1; fi
if [ "$before" != "$after" ]; then echo "FAIL: files left behind:"; comm -13 <(echo "$before") <(echo "$after"); fail=1; fi
echo "--- stderr (exit $rc):"; cat stderr.txt
exit $fail
