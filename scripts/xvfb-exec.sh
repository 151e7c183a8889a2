#!/usr/bin/env bash
# Runs a command under a private X server (Xvfb), for rendering without a display:
#   scripts/xvfb-exec.sh pvpython screenshot.py ...
# The server does not reset when its last client disconnects (-noreset): ParaView probes the
# rendering capabilities over one connection and then opens its window over another, and when the
# server was resetting between the two it aborted with "bad X server connection" (SIGABRT; 1 of 8
# runs back to back under xvfb-run -a, 4 of 20 with this script without -noreset). Xvfb also picks a
# free display itself and reports it once it accepts connections (-displayfd), and is waited for
# until it has exited, so runs side by side or back to back never share a server.
set -u
if ! command -v Xvfb >/dev/null; then
  echo "xvfb-exec: Xvfb not found: install it with scripts/install-deps.sh --with-paraview (package xvfb), or run with a DISPLAY" >&2
  exit 127
fi
work=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 2048x2048x24 -nolisten tcp -noreset 3>"$work/display" 2>"$work/xvfb.log" &
server=$!
stop_server() {
  kill "$server" 2>/dev/null
  wait "$server" 2>/dev/null
  rm -rf "$work"
}
trap 'stop_server; exit 130' INT TERM
for _ in $(seq 1 300); do  # up to 30 s on a loaded machine
  [ -s "$work/display" ] && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.1
done
if [ ! -s "$work/display" ]; then
  echo "xvfb-exec: Xvfb did not start within 30 s:" >&2
  cat "$work/xvfb.log" >&2
  stop_server
  exit 1
fi
DISPLAY=":$(tr -d '[:space:]' < "$work/display")" "$@"
rc=$?
stop_server
exit $rc
