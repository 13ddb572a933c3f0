#!/bin/bash
# The lubricated step against the dry one (issue 22), old and new `bench_lubrication`
# binaries alternated in one run: each round runs OLD then NEW at every N, and each binary
# itself alternates dry and wet steps on 1 and 2 threads (its rows "1 dry / 1 wet / 2 dry /
# 2 wet", twice; each row the median of ten alternating slices of STEPS/10 steps). Prints
# every row, then the median wet/dry ratio per binary, N and threads. Compare two builds of
# the same bench source: build the old commit with the new examples/bench_lubrication.rs.
# usage: tools/bench_lubrication/run.sh OLD_BIN NEW_BIN [ROUNDS [N_LIST [STEPS]]]
#   e.g. tools/bench_lubrication/run.sh /work/bench22/old_bench_lubrication \
#          target/release/examples/bench_lubrication 3 "2000 16000" 1000
set -u
old=$1; new=$2; rounds=${3:-3}; ns=${4:-"2000 16000"}; steps=${5:-1000}
log=$(mktemp)
for r in $(seq "$rounds"); do
  for n in $ns; do
    for which in old new; do
      bin=$old; [ "$which" = new ] && bin=$new
      "$bin" "$n" "$steps" 2> /dev/null | awk -v r="$r" -v w="$which" '
        $3 == "dry" { dry = $4 }
        $3 == "lubricated" { printf "round %s %-3s N %6s threads %s dry %s wet %s wet/dry %s\n", r, w, $1, $2, dry, $4, $6 }' \
        | tee -a "$log"
    done
  done
done
echo "median wet/dry, dry and wet particle-steps/s (every row of every round):"
python3 - "$log" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    f = line.split()
    rows.setdefault((f[2], int(f[4]), int(f[6])), []).append((float(f[8]), float(f[10]), float(f[12])))
for (which, n, t), v in sorted(rows.items(), key=lambda kv: (kv[0][1], kv[0][2], kv[0][0] != "old")):
    med = [statistics.median(x[k] for x in v) for k in range(3)]
    print(f"{which:3s} N {n:6d} threads {t}: wet/dry median {med[2]:.3f} (dry {med[0]:.3e}, wet {med[1]:.3e}; "
          f"ratios {' '.join(f'{x[2]:.3f}' for x in v)})")
PY
rm -f "$log"
