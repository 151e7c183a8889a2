#!/usr/bin/env bash
# The outputs of one run are published together or not at all: a write or a rename that fails
# late in a run (made to fail by the LD_PRELOAD shim fail_io.c) leaves none of the run's outputs,
# the inputs byte-identical, and a non-zero exit with a message naming the file. Each scenario
# also runs once without the failure, to show that the outputs it checks for are the ones written.
#   partial_outputs.sh BIN_DIR INPUTS_DIR FAIL_IO_SO
set -u
bin=$1 inputs=$2 shim=$3
fails=0
# scenario NAME "OUTPUTS..." FAIL_VAR=TEXT EXPECTED -- TOOL ARGS...
scenario() {
  local name=$1 outputs=$2 fail=$3 expected=$4
  shift 5
  local dir
  dir=$(mktemp -d)
  cp -r "$inputs"/. "$dir"/
  (
    cd "$dir" || exit 1
    sums=$(find . -type f -exec md5sum {} + | sort -k2)
    # Control: without the failure every output is written.
    if ! "$@" >ok.log 2>&1; then echo "FAIL $name: the control run failed:"; cat ok.log; exit 1; fi
    for f in $outputs; do [ -e "$f" ] || { echo "FAIL $name: the control run did not write $f"; exit 1; }; rm -rf "$f"; done
    rm -f ok.log
    env LD_PRELOAD="$shim" "$fail" "$@" >out.log 2>err.log
    rc=$?
    bad=0
    [ "$rc" -ne 0 ] || { echo "FAIL $name: exit 0 with $fail"; bad=1; }
    grep -qF -- "$expected" err.log || { echo "FAIL $name: stderr lacks: $expected"; bad=1; }
    for f in $outputs; do [ ! -e "$f" ] || { echo "FAIL $name: $f left behind"; bad=1; }; done
    left=$(find . -name '*.tmp.*' -o -name '.tbc-write-check*')
    [ -z "$left" ] || { echo "FAIL $name: temporary files left: $left"; bad=1; }
    rm -f out.log err.log.keep
    now=$(find . -type f ! -name err.log ! -name out.log -exec md5sum {} + | sort -k2)
    # The control run's outputs were removed, so only the inputs remain to compare.
    [ "$now" = "$sums" ] || { echo "FAIL $name: inputs changed or files left:"; diff <(echo "$sums") <(echo "$now"); bad=1; }
    echo "--- $name (exit $rc): $(cat err.log)"
    exit $bad
  ) || fails=$((fails + 1))
  rm -rf "$dir"
}

pack_args=(--width 1e-5 --height 1e-5 --particles 200 -o x.h5 --vtp x.vtp --summary x.json)
scenario pack_summary_write "x.h5 x.vtp x.json" TBC_FAIL_OPEN=x.json.tmp "x.json" -- "$bin/pack" "${pack_args[@]}"
scenario pack_vtp_write "x.h5 x.vtp x.json" TBC_FAIL_OPEN=x.vtp.tmp "x.vtp" -- "$bin/pack" "${pack_args[@]}"
scenario pack_last_rename "x.h5 x.vtp x.json" TBC_FAIL_RENAME=x.json "x.json: cannot rename" -- "$bin/pack" "${pack_args[@]}"
scenario sem2mesh_json_write "l.png l.json l_interfaces.csv l_overlay.png" TBC_FAIL_OPEN=l.json.tmp "l.json" -- \
  "$bin/sem2mesh" sem_good.png --pixel-size 1e-7 -o l.png
scenario post_report_json_write "r.json r.md" TBC_FAIL_OPEN=r.json.tmp "r.json" -- "$bin/post" report post_results.h5 --times A=300 -o r.json
scenario post_vtk_pvd_write "s.pvd s_0000.vtp" TBC_FAIL_OPEN=s.pvd.tmp "s.pvd" -- "$bin/post" vtk post_results.h5 -o s.pvd
# simulate: the results are not published when the summary fails (the spooled frames stay for a
# rerun to replace, as after any failed run).
scenario simulate_summary_write "r.h5 s.json" TBC_FAIL_OPEN=s.json.tmp "s.json" -- \
  bash -c '"$0" "$@"; rc=$?; rm -rf r.h5.frames; exit $rc' "$bin/simulate" sim_good.toml -o r.h5 --summary s.json
# A run that fails at its end keeps its checkpoint (it is removed only once the results are
# published), so that --resume finishes the run; then the checkpoint and the spool go.
(
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  cp -r "$inputs"/. "$dir"/
  cd "$dir" || exit 1
  { cat sim_good.toml; printf '[output]\ntimes = [0.5, 1.0]\n[checkpoint]\nevery_steps = 1\n'; } > ck.toml
  env LD_PRELOAD="$shim" TBC_FAIL_OPEN=s.json.tmp "$bin/simulate" ck.toml -o r.h5 --summary s.json -q 2>err.log
  [ $? -ne 0 ] || { echo "FAIL checkpoint_kept: exit 0"; exit 1; }
  [ ! -e r.h5 ] && [ ! -e s.json ] || { echo "FAIL checkpoint_kept: an output was left"; exit 1; }
  [ -f r.checkpoint.h5 ] || { echo "FAIL checkpoint_kept: the checkpoint was removed by a failed run"; exit 1; }
  "$bin/simulate" --resume r.checkpoint.h5 --summary s.json -q || { echo "FAIL checkpoint_kept: the resume failed"; exit 1; }
  [ -f r.h5 ] && [ -f s.json ] || { echo "FAIL checkpoint_kept: the resume wrote no results"; exit 1; }
  [ ! -e r.checkpoint.h5 ] && [ ! -e r.checkpoint.prev.h5 ] && [ ! -e r.h5.frames ] ||
    { echo "FAIL checkpoint_kept: checkpoint or spool left after the finished run"; exit 1; }
  echo "--- checkpoint_kept: $(cat err.log | tail -1)"
) || fails=$((fails + 1))
[ "$fails" -eq 0 ] && echo "partial outputs: ok" || { echo "$fails scenario(s) failed"; exit 1; }
