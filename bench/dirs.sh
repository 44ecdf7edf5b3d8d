# Sourced by bench/run.sh and bench/scale.sh: their two arguments, BUILD_DIR
# (default build/) and RESULTS_DIR (default bench/results/, made if missing),
# as absolute paths ROOT, BUILD, OUT and BIN (BUILD/bin).
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$(cd "${1:-$ROOT/build}" && pwd)"
OUT="${2:-$ROOT/bench/results}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
BIN="$BUILD/bin"
