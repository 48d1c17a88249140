# Shared by the eval/cluster tests: the small evaluation they all run, and checks.
#   LINESEG  the lineseg executable;  WORK  a scratch folder (emptied)
set -euo pipefail
LINESEG="$1"
WORK="$2"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$WORK"
mkdir -p "$WORK"
# The evaluation every recipe splits: 6 random corridors (seed 3), two methods.
EVAL_ARGS=(eval --random 6 --seed 3 --methods paper,felzenszwalb --quiet)
export CI=1

fail() { echo "FAIL: $*" >&2; exit 1; }
records() { if [ -f "$1/records.jsonl" ]; then grep -c $'}$' "$1/records.jsonl" || true; else echo 0; fi; }
# The one-machine result the shards are compared with.
one_machine() { "$LINESEG" "${EVAL_ARGS[@]}" --out "$WORK/one" >/dev/null; }
same() { /usr/bin/python3 "$HERE/compare_results.py" "$1" "$2"; }
