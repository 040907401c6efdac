# Shared by scripts/run and scripts/test: the build folder and the configure+build step.
# shellcheck shell=bash
HBF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HBF_BUILD_DIR="${HBF_BUILD_DIR:-$HBF_ROOT/build/release}"
HBF_JOBS="${HBF_JOBS:-$(nproc 2>/dev/null || echo 2)}"
# ccache keys on absolute paths unless told the project root: with it, every clone (CI's included)
# shares one cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$HBF_ROOT}"

# hbf_build [targets...]: configure (Release, ccache when present) and build.
hbf_build() {
  mkdir -p "$HBF_BUILD_DIR"
  if [ ! -f "$HBF_BUILD_DIR/CMakeCache.txt" ]; then
    cmake -S "$HBF_ROOT" -B "$HBF_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >"$HBF_BUILD_DIR/configure.log" 2>&1 || {
      cat "$HBF_BUILD_DIR/configure.log" >&2
      echo "cmake configure failed (log above)" >&2; return 1; }
  fi
  local args=()
  for t in "$@"; do args+=(--target "$t"); done
  cmake --build "$HBF_BUILD_DIR" -j "$HBF_JOBS" "${args[@]}"
}
