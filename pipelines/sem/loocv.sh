#!/usr/bin/env bash
# Leave-one-out cross-validation of sem2mesh's tuning constants on the annotated NASA EBC images
# (../shared/data/sem/*_annot.tif, 4 images). Every combination of the grid below is run on every
# image (sem_eval); for each image held out, the combination with the highest worst oxide IoU on the
# other three, among those with every thickness error there within 5 %, is applied to it.
# Writes OUT/scores.csv (every candidate on every image) and OUT/loocv.json (the folds), and the
# same for the method without the dark-line edge and the speck zone (*_without_rules.*).
# Usage: pipelines/sem/loocv.sh [BUILD_DIR] [OUT_DIR]    (defaults: build-img, pipelines/sem/results)
# About 7 min of one core (432 + 28 candidates x 4 images, 1024 px each).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build-img}
out=${2:-$root/pipelines/sem/results}
data=${SEM_DATA:-$root/../shared/data/sem}
mkdir -p "$out"
# The defaults (candidate 0) lie inside the grid; values around them, 0 switching a feature off.
nice "$build/bin/sem_eval" --data "$data" \
  --grid void_split=0.1,0.2,0.3 \
  --grid void_weight=0.25,0.5,1 \
  --grid texture_weight=0.01,0.02,0.04 \
  --grid valley_depth=0,0.005,0.007,0.01 \
  --grid speck_radius=0,0.008,0.014,0.02 \
  --max-thickness-error 0.05 \
  --csv "$out/scores.csv" --loocv "$out/loocv.json"
# The same without the dark-line edge and the speck zone (the method before 2026-12-13): what the
# two rules add to the held-out figures.
nice "$build/bin/sem_eval" --data "$data" --param valley_depth=0 --param speck_radius=0 \
  --grid void_split=0.1,0.2,0.3 \
  --grid void_weight=0.25,0.5,1 \
  --grid texture_weight=0.01,0.02,0.04 \
  --max-thickness-error 0.05 \
  --csv "$out/scores_without_rules.csv" --loocv "$out/loocv_without_rules.json"
