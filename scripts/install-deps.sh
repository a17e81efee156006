#!/usr/bin/env bash
# Installs every Debian package sievelab uses. Idempotent; needs root (or sudo).
#   scripts/install-deps.sh            everything: core, CLI, off-screen renderer, window, Python module, tests
#   scripts/install-deps.sh --headless core + CLI + Python module + tests only (no GLFW, no ImGui)
#   scripts/install-deps.sh --peers    also the peer DEM codes (LIGGGHTS, LAMMPS) for bench/cross-checks,
#                                      clang 16 (fuzzing), python3-meshio (reads the VTK dumps back in a test)
#                                      and python3-matplotlib (the cross-check plot)
#   scripts/install-deps.sh --ci       what .ci/run uses beyond the default: LIGGGHTS (a test runs the exported
#                                      deck), clang 16 (the sanitizer and fuzz trees), python3-meshio; not
#                                      LAMMPS (the bench only)
set -euo pipefail
headless=0; peers=0; ci=0
for a in "$@"; do
  case "$a" in
    --headless) headless=1 ;;
    --peers) peers=1 ;;
    --ci) ci=1 ;;
    *) echo "install-deps.sh: unknown option '$a' (use --headless, --peers or --ci)" >&2; exit 2 ;;
  esac
done
SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
pkgs=(build-essential cmake ninja-build pkg-config
      libeigen3-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
      libgtest-dev libgmock-dev libbenchmark-dev libxml2-dev
      libstb-dev libosmesa6-dev libegl-dev libgl-dev libegl-mesa0 zlib1g-dev fonts-dejavu-core ffmpeg
      python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib)  # the Python module
if [ "$headless" = 0 ]; then
  pkgs+=(libglfw3-dev libimgui-dev xvfb xauth)
fi
if [ "$peers" = 1 ]; then
  pkgs+=(liggghts lammps clang-16 libclang-rt-16-dev python3-meshio python3-matplotlib)  # peers, the fuzz compiler, an independent VTK
  # reader, and the plots of the cross-check (scripts/plot_crosscheck.py)
elif [ "$ci" = 1 ]; then
  pkgs+=(liggghts clang-16 libclang-rt-16-dev python3-meshio)
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${pkgs[@]}"
