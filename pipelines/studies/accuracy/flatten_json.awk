# Flattens a pretty-printed JSON file (one key per line, as nlohmann::json::dump(2) writes it) into
# "a.b.c value" lines, objects only: members of arrays are left out. In awk rather than jq because
# it keeps each value as the tool wrote it (jq would print 300.0 as 300).
function key(s) { sub(/^"/, "", s); sub(/".*$/, "", s); return s }
{
  line = $0; sub(/^[ \t]+/, "", line); sub(/[ \t]*,$/, "", line)
  if (line ~ /^"[^"]*": *[{[]$/) { ++depth; name[depth] = key(line); arr[depth] = (line ~ /\[$/) || (depth > 1 && arr[depth - 1]); next }
  if (line ~ /^[{[]$/) { ++depth; name[depth] = ""; arr[depth] = (line == "[") || (depth > 1 && arr[depth - 1]); next }
  if (line ~ /^[}\]]$/) { --depth; next }
  if (line ~ /^"[^"]*": / && !(depth > 0 && arr[depth])) {
    p = ""; for (i = 1; i <= depth; ++i) if (name[i] != "") p = p name[i] "."
    v = line; sub(/^"[^"]*": */, "", v); gsub(/^"|"$/, "", v)
    print p key(line), v
  }
}
