#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds against, and nothing else.
# Safe to run again: apt-get skips what is already there. Needs root (or sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libopencv-dev          # images (sem2mesh, masks)
  libtiff-dev            # TIFF tags (sem2mesh: pixel size from FEI/Zeiss/ImageJ/resolution tags)
  libcgal-dev            # Delaunay triangulation (pack)
  libeigen3-dev          # linear algebra, sparse solvers
  libsuitesparse-dev     # CHOLMOD behind Eigen's CholmodSupport
  libopenblas0-pthread   # optimised BLAS for CHOLMOD (Debian's alternatives replace the reference BLAS):
                         # the supernodal solves are dgemv/dtrsv; 45k-disc thermal cycle 126 -> 92 s
  libvtk9-dev            # ParaView files
  libhdf5-dev            # packings, results, checkpoints
  libcli11-dev           # command lines
  libtomlplusplus-dev    # scene files
  nlohmann-json3-dev     # summary JSON files
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev       # benchmarks
  clang libclang-rt-14-dev  # libFuzzer targets (tests/fuzz)
  calculix-ccx           # finite-element reference of the TBC cell (pipelines/fem, tests/unit/fem)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
