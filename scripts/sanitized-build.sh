# Sourced by scripts/test-sanitized and scripts/fuzz: both use one clang build in
# build-sanitize/, with AddressSanitizer and UndefinedBehaviorSanitizer everywhere and the
# library instrumented for libFuzzer's coverage. The library is built once for the sanitized
# test suite and the fuzzers (before, each phase of .ci/run built its own).
# -O1 with line tables only (-g1): reports keep file and line, and the build is 2.5 to 4 times
# faster than RelWithDebInfo's -O2 -g. File by file, not as a unity build (UUVTRACK_UNITY_BUILD=OFF),
# unlike scripts/setup.sh's: CI thereby also builds each source alone, as a developer's ccache build
# does, so that a name one file uses but only another file of its unity group defines is an error
# here rather than a silent call of the other file's function.
# Usage: sanitized_build ROOT TARGET...  (no TARGET: the library, the tests and the fuzzers)

sanitized_build() {
  local root=$1
  shift
  local missing=()
  for p in clang libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "sanitized build: installing ${missing[*]}" >&2
    local sudo=""
    [[ $(id -u) -eq 0 ]] || sudo="sudo"
    $sudo apt-get update -q >&2
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}" >&2
  fi
  CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DUUVTRACK_SANITIZE=ON -DUUVTRACK_FUZZ=ON -DUUVTRACK_UNITY_BUILD=OFF \
    -DUUVTRACK_BUILD_BENCHMARKS=OFF -DUUVTRACK_BUILD_PYTHON=OFF -DUUVTRACK_BUILD_EXAMPLES=OFF \
    >/dev/null
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$root/build-sanitize" -j"${UUVTRACK_SANITIZED_BUILD_JOBS:-$(nproc)}" "${targets[@]}" >&2
}
