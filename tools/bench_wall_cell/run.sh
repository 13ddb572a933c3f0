#!/bin/bash
# The wall-shear cell against the periodic cell (issue 23), old and new builds alternated in
# one run: particle-steps/s of the shear phase (summary.json's particle_steps_per_s; N counts
# the wall particles, which are in every force pass) for 1 and 2 threads, with and without
# [profiles]. usage: tools/bench_wall_cell/run.sh OLD_BIN NEW_BIN [ROUNDS]
set -u
here=$(cd "$(dirname "$0")" && pwd)
old=$1; new=$2; rounds=${3:-1}
out=$(mktemp -d)
for r in $(seq "$rounds"); do
  for t in 1 2; do
    for scene in periodic wall wall_profiles; do
      for which in old new; do
        bin=$old; [ $which = new ] && bin=$new
        dir=$out/${which}_${scene}_$t
        rm -rf "$dir"
        if "$bin" run "$here/$scene.toml" --out "$dir" --threads $t > /dev/null 2> "$dir.log"; then
          python3 -c "import json,sys;d=json.load(open('$dir/summary.json'));print(f\"round $r threads $t {'$scene':14s} $which {d['particle_steps_per_s']/1e6:6.3f}e6 particle-steps/s  (N {d['particles']}, {d['steps']} steps, mu {d['mu']:.4f} +- {d.get('mu_err',float('nan')):.4f}, phi {d['phi']:.4f})\")"
        else
          echo "round $r threads $t $scene $which FAILED: $(tail -1 "$dir.log")"
        fi
      done
    done
  done
done
rm -rf "$out"
