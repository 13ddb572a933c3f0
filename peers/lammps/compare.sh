#!/usr/bin/env bash
# Cross-check rheocal against LAMMPS (GRANULAR) on the same packing and contact law, at
# imposed volume: for each φ in $PHIS, rheocal prepares and shears shear_phi.toml, its
# prepared packing is exported to LAMMPS and sheared by in.shear, and both time series are
# measured by rheocal's estimator; then a side-by-side speed run on the φ = first packing
# (1 thread / 1 rank, then 2 threads / 2 MPI ranks). Needs `lmp` (apt-get install lammps;
# mpirun from openmpi-bin for 2 ranks). Usage: peers/lammps/compare.sh [WORK_DIR]
# Environment: PHIS (default "0.58 0.60"), STRAIN (default: the scene's 10), SPEED_STRAIN
# (default 0.3), NICE (default 10). Each φ costs ~3 min of rheocal and ~6 min of LAMMPS on
# an idle core. A run whose output is already in WORK_DIR is reused (delete the folder to
# start afresh), so an interrupted comparison resumes where it stopped.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=${1:-$root/target/peer-lammps}
phis=${PHIS:-0.58 0.60}
speed_strain=${SPEED_STRAIN:-0.3}
nice_level=${NICE:-10}
command -v lmp >/dev/null || { echo "error: lmp not found (apt-get install -y lammps)" >&2; exit 2; }
(cd "$root" && cargo build --release --quiet --bin rheocal --example peer_lammps)
rheocal=$root/target/release/rheocal
peer=$root/target/release/examples/peer_lammps
run() { nice -n "$nice_level" "$@"; }
mkdir -p "$work"

# The scene for one φ (and optionally another strain / a loaded packing) in folder $1.
scene_for() {
    local dir=$1 phi=$2 strain=$3 load=${4:-}
    mkdir -p "$dir"
    sed -e "s/^solid_fraction = .*/solid_fraction = $phi/" \
        -e "s/^strain = .*/strain = $strain/" "$here/shear_phi.toml" > "$dir/scene.toml"
    if [ -n "$load" ]; then
        # Enough samples for the estimator over a short strain (it wants ≥ 50).
        sed -i -e "s/^sample_strain = .*/sample_strain = $(awk -v s="$strain" 'BEGIN {print s / 60}')/" "$dir/scene.toml"
        sed -i -e "s|^save_packing = .*|load_packing = \"$load\"|" \
            -e "s/^steady_strain = .*/steady_strain = 0.0/" "$dir/scene.toml"
    fi
}

first=""
for phi in $phis; do
    dir=$work/phi$phi
    scene_for "$dir" "$phi" "${STRAIN:-10.0}"
    if [ ! -f "$dir/ours/summary.json" ]; then
        echo "== phi $phi: rheocal (1 thread)" >&2
        run "$rheocal" run "$dir/scene.toml" --out "$dir/ours" --threads 1 --quiet >&2
    fi
    # shellcheck disable=SC2207
    vars=($("$peer" export "$dir/scene.toml" "$dir/packing.json" "$dir/packing.data"))
    if [ -z "$first" ]; then
        first=$phi
        e=$(lmp -log none -echo none -in "$here/in.collision" "${vars[@]}" | sed -n 's/^restitution //p')
        echo "LAMMPS binary collision with the exported law: restitution $e (scene: $(sed -n 's/^restitution = \([0-9.]*\).*/\1/p' "$here/shear_phi.toml"))"
    fi
    if ! grep -q "^Loop time of" "$dir/lammps.log" 2>/dev/null; then
        echo "== phi $phi: LAMMPS (1 rank)" >&2
        run lmp -echo none -screen none -log "$dir/lammps.log" -in "$here/in.shear" "${vars[@]}" \
            -var out "$dir/lammps.series"
    fi
    "$peer" table "$dir/scene.toml" "$dir/ours/summary.json" "$dir/lammps.series" "$dir/lammps.log"
done

# Speed, side by side on the first packing: a short shear from it in each code.
dir=$work/speed
scene_for "$dir" "$first" "$speed_strain" "$work/phi$first/packing.json"
vars=($("$peer" export "$dir/scene.toml" "$work/phi$first/packing.json" "$dir/packing.data"))
mpi=()
command -v mpirun >/dev/null && mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
echo "speed at phi $first, N from the scene, strain $speed_strain (particle-steps/s; load average $(cut -d" " -f1 /proc/loadavg)):"
for n in 1 2; do
    # (The estimator's warnings about this short window go to the log: only the speed counts.)
    "$rheocal" run "$dir/scene.toml" --out "$dir/ours$n" --threads "$n" --quiet >"$dir/ours$n.log" 2>&1
    ours=$(sed -n 's/.*"particle_steps_per_s": \([0-9.e+-]*\).*/\1/p' "$dir/ours$n/summary.json")
    if [ "$n" = 1 ]; then
        lmp -echo none -screen none -log "$dir/lammps$n.log" -in "$here/in.shear" "${vars[@]}" -var out "$dir/lammps$n.series"
    elif [ ${#mpi[@]} -gt 0 ]; then
        "${mpi[@]}" lmp -echo none -screen none -log "$dir/lammps$n.log" -in "$here/in.shear" "${vars[@]}" -var out "$dir/lammps$n.series"
    else
        echo "  $n: rheocal $ours; no mpirun for LAMMPS"; continue
    fi
    lmp_speed=$(awk '/^Loop time of/ {t=$4; s=$9; n=$12} END {printf "%.4e", n*s/t}' "$dir/lammps$n.log")
    awk -v n="$n" -v a="$ours" -v b="$lmp_speed" \
        'BEGIN {printf "  %s thread(s)/rank(s): rheocal %.3e, LAMMPS %.3e, ratio %.2f\n", n, a, b, a/b}'
done
