#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), builds sarcomere in build/
# (Release), then runs the default scene or the whole test suite.
#   scripts/setup.sh run    build and run the default scene
#   scripts/setup.sh test   build and run every test (ctest)
set -euo pipefail
cd "$(dirname "$0")/.."
action=${1:-run}

# OpenBLAS replaces the reference BLAS under MUMPS and UMFPACK (3-5 times
# faster factorisations); openmpi-bin provides mpirun. Debian's python3 with
# matplotlib and numpy draws the plots (scripts/plot_statistics.py), with VTK
# under a virtual X server the gallery (scripts/make_gallery.py), with h5py
# the test files (scripts/make_test_fields.py).
packages=(cmake make g++ perl ccache numdiff clang-format libdeal.ii-dev
  libopenblas0-pthread openmpi-bin python3 python3-numpy python3-matplotlib
  python3-h5py python3-vtk9 xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"

case $action in
  run)
    build/sarcomere prm/default.prm
    ;;
  test)
    # The MPI tests run mpirun, which OpenMPI refuses as root unless told.
    if [ "$(id -u)" -eq 0 ]; then
      export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    fi
    cd build
    ctest -j"$jobs" --output-on-failure
    ;;
  *)
    echo "usage: scripts/setup.sh run|test" >&2
    exit 2
    ;;
esac
