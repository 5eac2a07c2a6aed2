#!/usr/bin/env bash
# Installs what uuvtrack needs (Debian packages only) and builds it in build/. Idempotent:
# packages already present are not reinstalled, and the build is incremental.
# Usage: scripts/setup.sh [--with-browser] [TARGET ...]
#   --with-browser  adds chromium for the report test
#   TARGET ...      builds only these CMake targets (e.g. uuvtrack_cli: the program alone, as
#                   scripts/uuvtrack does); none: everything (library, program, tests,
#                   benchmarks, examples, Python extension)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(build-essential cmake pkg-config git
          libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libmuparser-dev
          libnlopt-cxx-dev
          libgtest-dev libgmock-dev libbenchmark-dev
          pybind11-dev python3-dev python3-numpy python3-scipy python3-matplotlib python3-pytest
          python3-pandas  # RunResult.to_pandas() and its test (optional for a user)
          python3-pytest-xdist  # the Python tests on every core (scripts/test; not for a user)
          libopenmpi-dev openmpi-bin)  # MPI only for the optional -DUUVTRACK_MPI=ON (scripts/test-mpi)
targets=()
for arg in "$@"; do
  if [[ "$arg" == "--with-browser" ]]; then packages+=(chromium); else targets+=(--target "$arg"); fi
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""; [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -q >&2
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}" >&2
fi

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" "${targets[@]}" >&2
