#!/usr/bin/env bash
# stripcheck setup: install every Debian 12 package the project needs (idempotent: only
# what is missing), then configure and build in Release into build/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(
  cmake g++ make pkg-config          # toolchain
  libdeal.ii-dev                     # FEM, ParameterHandler scenes (Trilinos, p4est, MPI, UMFPACK)
  libeigen3-dev                      # BEM dense linear algebra
  libsuitesparse-dev                 # CHOLMOD: the FEM condensation's sparse Cholesky
  libopenblas0-serial                # BLAS/LAPACK for CHOLMOD's supernodes (Debian's alternative
                                     # to the reference libblas3: one thread, 2-3x its speed)
  libgtest-dev                       # tests
  libbenchmark-dev                   # benchmarks
  gnuplot-nox                        # PNG plots
  openmpi-bin                        # mpirun for parallel FEM runs (and the np = 2 test)
  chromium                           # headless rendering of report.html (its test)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
