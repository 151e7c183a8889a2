#!/usr/bin/env bash
# Installs the Debian packages (if missing) and builds everything into build/ (tools in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
# GNU nproc follows OMP_NUM_THREADS (scripts/run-tests.sh sets it to 1): count the cores without it.
cmake --build build -j"$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)"
