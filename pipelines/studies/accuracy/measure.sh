#!/usr/bin/env bash
# The convergent measures of one TBC run of the accuracy study (issue 8), from DIR/results.h5 and
# DIR/flat.txt (post report flattened). Writes DIR/measures.txt, "key value" lines:
#   probe.<P>.<X> <sigma_xx> and probe.<P>.<X>.count <n>   P1..P6 at the points X of POINTS: the
#       probe's value of post report (the main job's probes: recovered by a least-squares fit over
#       the particles of the probe's layer within the fit radius; count: the fit's particles,
#       fit_count, else the particles within the probe radius; null probes are left out)
#   window.<W>.<X> <sigma_xx> and .count <n>   the area-weighted mean sigma_xx over a fixed box W of
#       one layer (post table --region): the convergent stand-in for the layer extremes
#   mean.<L>.<X> <sigma_xx>   the interior mean of layer L (post report with a fixed --edge-margin)
# Why windows and not the per-particle extremes: a particle's sigma_xx carries a packing noise of the
# order of the signal at one disc, and the max over n noisy values grows with n (the BC sigma_xx max
# at D: 1.11 / 1.34 / 1.82 / 1.98 GPa at 4k / 16k / 45k / 180k discs; the TGO min at D -1.65 to
# -3.43 GPa), so an error against the finest run's extreme measures the noise, not convergence. The
# mean over a box of fixed physical size converges with the field.
# The boxes: WINDOWS (from the Makefile), "name:layer:x0,y0,x1,y1" in um, at the places where the
# extremes of the interior sigma_xx sit in the 45k and 180k runs (interface valley x = 6 um, peaks
# x = 0 and 12 um, the TGO/TC flanks x = 3 and 9 um), 2 x 2 um (1.5 um wide at the mirror edges).
# Usage: DIR=out/runs/NAME BIN=... POINTS="A D" WINDOWS="..." bash measure.sh
set -euo pipefail
: "${DIR:?}" "${BIN:?}"
POINTS=${POINTS:-A D}
WINDOWS=${WINDOWS:-}
flat=$DIR/flat.txt
out=$DIR/measures.txt.tmp
: > "$out"
for X in $POINTS; do
  awk -v X="$X" '
    $1 ~ "^probes\\.P[0-9]+\\." X "\\.sigma_xx$" && $2 != "null" { split($1, k, "."); print "probe." k[2] "." X, $2 }
    $1 ~ "^probes\\.P[0-9]+\\." X "\\.count$" { split($1, k, "."); c[k[2]] = $2 }
    $1 ~ "^probes\\.P[0-9]+\\." X "\\.fit_count$" { split($1, k, "."); f[k[2]] = $2 }
    $1 ~ "^layers\\.[A-Za-z]+\\." X "\\.interior\\.sigma_xx_mean$" { split($1, k, "."); print "mean." k[2] "." X, $2 }
    END { for (p in c) print "probe." p "." X ".count", (p in f) ? f[p] : c[p] }' "$flat" >> "$out"
done
[[ -f $DIR/results.h5 ]] || { echo "measure.sh: no $DIR/results.h5 (windows need it: rerun the case)" >&2; exit 1; }
times=$(tr ',' '\n' < "$DIR/points" | awk -F= -v P="$POINTS" 'BEGIN { n = split(P, p, " "); for (i = 1; i <= n; ++i) want[p[i]] = 1 } ($1 in want) { print $1, $2 }')
for w in $WINDOWS; do
  IFS=: read -r name layer box <<< "$w"
  m=$(echo "$box" | awk -F, '{ printf "%g,%g,%g,%g", $1 * 1e-6, $2 * 1e-6, $3 * 1e-6, $4 * 1e-6 }')
  # a box with no particle of its layer in some frame (post refuses the table): left out, noted
  if ! "$BIN/post" -q table "$DIR/results.h5" --region "$m:$layer" -o "$DIR/window.csv" 2> "$DIR/log.measure.$name"; then
    echo "measure.sh: $(basename "$DIR"): window $name left out: $(cat "$DIR/log.measure.$name")" >&2; continue
  fi
  rm -f "$DIR/log.measure.$name"
  # columns frame,time,count,sxx,...: the frame at each point's time
  while read -r X t; do
    awk -F, -v X="$X" -v t="$t" -v w="$name" 'NR > 1 && $2 + 0 == t + 0 { if ($3 > 0) print "window." w "." X, $4; print "window." w "." X ".count", $3; found = 1 }
      END { if (!found) { print "measure.sh: window " w ": no frame at t = " t > "/dev/stderr"; exit 1 } }' "$DIR/window.csv" >> "$out"
  done <<< "$times"
done
rm -f "$DIR/window.csv"
mv "$out" "$DIR/measures.txt"
