#!/usr/bin/env bash
# Byte comparison of two result folders (tribo dem-results or tribo paper outputs), ignoring only
# what differs between any two runs: the run id of the result marker, the command line recorded in
# run.toml and README.md, and the wall times. Used to show that a change is bit-identical:
#   tools/compare-results.sh BEFORE AFTER   (exit 0: identical; else lists the differing files)
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BEFORE AFTER" >&2; exit 2; }
a=$1 b=$2
strip() {  # the file with its run-to-run fields blanked (CSV columns named wall_time* dropped)
  awk -F, -v OFS=, '/^[a-z_]+(,[a-z0-9_]+)+$/ && /wall_time/ {drop=""; for (i = 1; i <= NF; i++) if ($i ~ /wall_time/) drop = drop " " i}
    drop != "" && !/^#/ {n = split(drop, d, " "); for (k = 1; k <= n; k++) $(d[k]) = "-"} {print}' "$1" |
  sed -E -e '/^run_id = /d' -e '/^wall_time_s,/d' -e '/[Ww]all[ _]time/d' -e 's/\(([0-9.]+ s)\)/(TIME)/g' |
    awk 'BEGIN{skip=0} /^command_line = """/{skip=1; next} skip&&/^"""/{skip=0; next} skip{next} /^command_line = /{next} /^Made by our own DEM with/{next} {print}'
}
n=0 diff_count=0
while IFS= read -r -d '' f; do
  rel=${f#"$a"/}
  n=$((n + 1))
  if [ ! -f "$b/$rel" ]; then echo "only in $a: $rel"; diff_count=$((diff_count + 1)); continue; fi
  case "$rel" in
    *.png|*.svg) cmp -s "$f" "$b/$rel" || { echo "differs (image): $rel"; } ;;
    *) cmp -s <(strip "$f") <(strip "$b/$rel") || { echo "differs: $rel"; diff_count=$((diff_count + 1)); } ;;
  esac
done < <(find "$a" -type f -print0 | sort -z)
while IFS= read -r -d '' f; do
  rel=${f#"$b"/}
  [ -f "$a/$rel" ] || { echo "only in $b: $rel"; diff_count=$((diff_count + 1)); }
done < <(find "$b" -type f -print0 | sort -z)
echo "compared $n files: $diff_count differ (images reported, not counted)"
[ "$diff_count" -eq 0 ]
