# Sourced by the pipeline scripts: reading the tools' JSON summaries without jq (not on a fresh
# Debian machine). jget KEY FILE prints the first scalar value of "KEY" in FILE (a number, or a
# string without its quotes); the summaries are flat, one object, so the first match is the key.
jget() { grep -o "\"$1\": *[^,}]*" "$2" | head -1 | sed -e 's/^[^:]*: *//' -e 's/^"//' -e 's/"$//'; }
