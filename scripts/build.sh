#!/usr/bin/env bash
# Installs the Debian packages (if missing) and builds everything into build/ (tools in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
