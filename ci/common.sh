# Shared by ci/test and ci/demo: configure and build one preset.
# LINESEG_PRESET selects it (default: release). Build trees live under build/<preset>.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PRESET="${LINESEG_PRESET:-release}"
BUILD="$ROOT/build/$PRESET"
JOBS="${LINESEG_JOBS:-$(nproc)}"

lineseg_build() {
  "$ROOT/ci/install-deps"
  cmake --preset "$PRESET" -S "$ROOT" >/dev/null
  cmake --build "$BUILD" -j "$JOBS"
}
