#!/usr/bin/env bash
# Issue 9, crashes and restarts lose nothing, on the main job's scene (1,500 discs, all four
# effects, a 10 min dwell; pipelines/tbc):
#  1. a run with a checkpoint after every increment, killed with SIGKILL at random moments (after
#     the first checkpoint, plus a random delay) and resumed each time, ends bit-identical to an
#     uninterrupted run without checkpoints (every frame field, bond field, label and probe);
#  2. after each kill no results file exists and every spooled frame (results.h5.frames/) is a
#     complete results file whose arrays all read back;
#  3. SIGTERM finishes the increment, writes a checkpoint and exits with 143 and a message;
#  4. the completed run leaves no spool folder and no checkpoint behind.
#   checkpoint_kill.sh SOURCE_DIR BIN_DIR COMPARE_RESULTS [SEED]
set -euo pipefail
src=$1 bin=$2 compare=$3 seed=${4:-$((RANDOM))}
RANDOM=$seed
echo "random seed $seed (rerun with this seed as the 4th argument to repeat the kill times)"
name=ctest-checkpoint
dir="$src/pipelines/tbc/out/$name"
rm -rf "$dir"
mkdir -p "$dir"
make -s -C "$src/pipelines/tbc" "out/$name/scene.toml" BIN="$bin" OUT=$name PARTICLES=1500 DWELL=600 HEAT_FRAMES=5 \
  DWELL_FRAMES=4 STEP_TOLERANCE=1e-2 PROBE_RADIUS=6e-7 > "$dir/log.make" 2>&1 || { tail -20 "$dir/log.make"; exit 1; }
cd "$dir"
"$bin/simulate" scene.toml -o ref.h5 -q
# The main job's scene checkpoints every 10 min of wall time; here after every increment.
grep -q '^every_minutes = ' scene.toml || { echo "scene.toml has no [checkpoint] every_minutes"; exit 1; }
sed 's/^every_minutes = .*/every_steps = 1/' scene.toml > scene_ck.toml

start() {  # the first run, or a resume of the last checkpoint
  if [[ -e run.checkpoint.h5 ]]; then "$bin/simulate" --resume run.checkpoint.h5 -q 2>> log.runs &
  else "$bin/simulate" scene_ck.toml -o run.h5 -q 2>> log.runs & fi
  pid=$!
}
kills=0
for k in 1 2 3; do
  before=$(stat -c %Y.%s run.checkpoint.h5 2> /dev/null || echo none)
  start
  # Kill after a checkpoint newer than the last one, then a random 0..1.6 s.
  for _ in $(seq 600); do
    now=$(stat -c %Y.%s run.checkpoint.h5 2> /dev/null || echo none)
    [[ $now != "$before" && $now != none ]] && break
    kill -0 $pid 2> /dev/null || break
    sleep 0.02
  done
  d=$((RANDOM % 1600))
  sleep "$((d / 1000)).$(printf %03d $((d % 1000)))"
  if kill -9 $pid 2> /dev/null; then
    wait $pid 2> /dev/null || true
    kills=$((kills + 1))
    [[ ! -e run.h5 ]] || { echo "kill $k: a results file exists after SIGKILL"; exit 1; }
    shopt -s nullglob
    frames=(run.h5.frames/frame_*.h5)
    shopt -u nullglob
    if ((${#frames[@]})); then "$compare" --readable "${frames[@]}" > /dev/null; fi
    echo "kill $k: SIGKILL, ${#frames[@]} spooled frames readable"
  else
    wait $pid
    echo "kill $k: the run had finished"
    break
  fi
done
if [[ ! -e run.h5 ]]; then
  before=$(stat -c %Y.%s run.checkpoint.h5 2> /dev/null || echo none)
  start
  for _ in $(seq 600); do  # a checkpoint of this run: it is in the time loop
    now=$(stat -c %Y.%s run.checkpoint.h5 2> /dev/null || echo none)
    [[ $now != "$before" && $now != none ]] && break
    kill -0 $pid 2> /dev/null || break
    sleep 0.02
  done
  if kill -TERM $pid 2> /dev/null; then
    rc=0
    wait $pid || rc=$?
    if ((rc != 0)); then
      ((rc == 143)) || { echo "SIGTERM: exit $rc, expected 143"; tail -5 log.runs; exit 1; }
      grep -q "interrupted: stopped by SIGTERM" log.runs || { echo "SIGTERM: no message"; tail -5 log.runs; exit 1; }
      [[ -e run.checkpoint.h5 ]] || { echo "SIGTERM: no checkpoint"; exit 1; }
      echo "SIGTERM: exit 143, checkpoint written: $(grep -o 'stopped by SIGTERM[^;]*' log.runs | tail -1)"
    fi
  else
    wait $pid
  fi
fi
if [[ ! -e run.h5 ]]; then
  "$bin/simulate" --resume run.checkpoint.h5 -q 2>> log.runs
fi
[[ -e run.h5 && ! -e run.h5.frames && ! -e run.checkpoint.h5 && ! -e run.checkpoint.prev.h5 ]] ||
  { echo "after completion: spool or checkpoints left"; ls; exit 1; }
echo "$kills SIGKILLs, then resumed to the end:"
"$compare" ref.h5 run.h5
cd - > /dev/null
rm -rf "$dir"
