#!/usr/bin/env bash
# Installs spinflate's build and run dependencies from Debian 12 packages.
# Idempotent: runs `apt-get update` only when a package is missing, then `apt-get install`.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev                 # Eigen 3.4
  libsundials-dev               # SUNDIALS 6.4 (IDAS, KLU linear solver)
  libsuitesparse-dev            # KLU, UMFPACK, CHOLMOD, AMD, COLAMD
  libopenblas0-pthread          # OpenBLAS: UMFPACK's and CHOLMOD's dense kernels (docs/performance.md; run on one thread)
  libhdf5-dev                   # HDF5 C library
  libyaml-cpp-dev               # yaml-cpp 0.7
  libgtest-dev                  # GoogleTest
  libspectra-dev                # Spectra (Krylov eigensolvers on Eigen)
  libcli11-dev                  # CLI11 command line
  libbenchmark-dev              # Google Benchmark
  libsuperlu-dev libmumps-dev   # SuperLU and MUMPS: only the solver comparison bench_sparse_direct
  libopenmpi-dev openmpi-bin    # OpenMPI: the sweep task farm spinflate-mpi (optional at build time)
  python3-h5py python3-matplotlib python3-numpy
  pybind11-dev python3-dev python3-pytest   # the Python module (optional at build time) and its tests
  clang-14 libclang-rt-14-dev   # the scenario-loader fuzz target (preset fuzz: libFuzzer + ASan + UBSan)
  paraview python3-paraview     # ParaView's pvbatch: the XDMF reader test (tests/viz) and docs/visualization.md
)
# --pictures: also what tools/paraview_pictures.py needs to render without a display.
if [ "${1:-}" = "--pictures" ]; then PACKAGES+=(xvfb xauth); fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}"
