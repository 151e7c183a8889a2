#!/usr/bin/env bash
# The README's first command: set up, build, and run the main job on the bundled default data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
make -C pipelines/tbc "$@"
