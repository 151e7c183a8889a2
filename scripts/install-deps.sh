#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds against, and nothing else.
# Safe to run again: apt-get skips what is already there. Needs root (or sudo).
#
# Optional: --with-paraview also sets up ParaView's pvpython for `make -C pipelines/tbc screenshot`
# (not needed to build or test). Debian 12's python3-paraview (which holds pvpython) conflicts
# with python3-vtk9, which libvtk9-dev needs: installing it would remove libvtk9-dev and break the
# build. So the flag installs the `paraview` package (for its dependencies; no conflict) and xvfb
# (an X server for rendering without a display), and unpacks paraview and python3-paraview under
# /opt/tbc-paraview (apt-get download + dpkg-deb -x, not registered with dpkg), with the wrapper
# /opt/tbc-paraview/bin/pvpython that points it at its libraries and modules and starts a private Xvfb when
# there is no DISPLAY. Remove it with rm -rf /opt/tbc-paraview.
set -euo pipefail
with_paraview=0
for arg in "$@"; do
  case "$arg" in
    --with-paraview) with_paraview=1 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "install-deps: unknown option '$arg' (known: --with-paraview)" >&2; exit 2 ;;
  esac
done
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
  jq                     # reading those JSON files in the pipelines (pipelines/lib/json.sh)
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev       # benchmarks
  clang libclang-rt-14-dev  # libFuzzer targets (tests/fuzz)
  calculix-ccx           # finite-element reference of the TBC cell (pipelines/fem, tests/unit/fem)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
[ "$with_paraview" -eq 1 ] || exit 0

# --- optional: pvpython (see the top of this file for why python3-paraview is unpacked, not installed)
pv_root=/opt/tbc-paraview
if [ -x "$pv_root/root/usr/bin/pvpython" ]; then
  echo "install-deps: $pv_root/root/usr/bin/pvpython present"
else
  echo "install-deps: installing paraview xvfb xauth; unpacking python3-paraview into $pv_root"
  $SUDO apt-get install -y -qq --no-install-recommends paraview xvfb xauth
  debs=$(mktemp -d)
  (cd "$debs" && apt-get download -o APT::Sandbox::User=root paraview python3-paraview >/dev/null)
  $SUDO mkdir -p "$pv_root/root" "$pv_root/bin"
  # Both unpacked: pvpython finds its Python modules next to the libraries it loads, so the
  # libraries must be these too (with the system's, it would pick python3-vtk9's modules and crash).
  for d in "$debs"/*.deb; do $SUDO dpkg-deb -x "$d" "$pv_root/root"; done
  rm -rf "$debs"
fi
# The wrapper and its X server starter are written on every run, so that an older install gets
# the current ones (scripts/xvfb-exec.sh says why not xvfb-run).
$SUDO install -m 755 "$(dirname "$0")/xvfb-exec.sh" "$pv_root/bin/xvfb-exec"
$SUDO tee "$pv_root/bin/pvpython" >/dev/null <<'WRAP'
#!/usr/bin/env bash
# pvpython of Debian's python3-paraview, unpacked here by scripts/install-deps.sh --with-paraview.
# Without a DISPLAY it runs under a private Xvfb (xvfb-exec, a copy of scripts/xvfb-exec.sh).
root=/opt/tbc-paraview/root/usr
export PYTHONPATH="$root/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$root/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
if [ -z "${DISPLAY:-}" ]; then exec /opt/tbc-paraview/bin/xvfb-exec "$root/bin/pvpython" "$@"; fi
exec "$root/bin/pvpython" "$@"
WRAP
$SUDO chmod +x "$pv_root/bin/pvpython"
echo "install-deps: pvpython -> $pv_root/bin/pvpython"
