# Sourced by the pipeline scripts: reading the tools' JSON files with jq (Debian package jq,
# installed by scripts/install-deps.sh). jget KEY FILE prints the first scalar value of "KEY" in
# FILE, in the file's order and at any depth (a number as jq writes it, a string without its
# quotes, true, false or null). A key that FILE lacks is a message naming both and status 1; an
# unreadable or malformed FILE is jq's message and its non-zero status.
jget() {
  local out
  out=$(jq -r --arg k "$1" 'first(tostream | select(length == 2 and .[0][-1] == $k) | .[1]) | "=" + tostring' "$2") || return
  [[ -n $out ]] || { echo "jget: $2: no key \"$1\"" >&2; return 1; }
  printf '%s\n' "${out#=}"
}
