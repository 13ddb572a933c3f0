#!/usr/bin/env bash
# Run every scene of tools/compare_builds/scenes with the rheocal binary BIN into OUT/<scene>/.
# Compare two builds (e.g. an old commit's and this one's, built side by side) with
#   tools/compare_builds/run.sh OLD_BIN old && tools/compare_builds/run.sh NEW_BIN new
#   python3 tools/compare_builds/compare.py old new
set -u
bin=$1; out=$2; here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
for s in "$here"/scenes/*.toml; do
  n=$(basename "$s" .toml)
  rm -rf "$out/$n"
  "$bin" run "$s" --out "$out/$n" --quiet > "$out/$n.log" 2>&1 || echo "FAIL $n (see $out/$n.log)"
done
