#!/usr/bin/env bash
# The LAMMPS side of the peer benchmark (issue 7): the floor scene in Debian's LAMMPS
# (GRANULAR package, /usr/bin/lmp) with the contact law matched to LIGGGHTS' (see
# lammps/floor.lammps), settled first, then timed_s of vibration at dt_s, timed by LAMMPS'
# "Loop time" of that run alone. Same options and result line as run_liggghts.sh.
#   bench/peers/run_lammps.sh --reps 3
set -euo pipefail
source "$(dirname "$0")/peer_lib.sh"
peer_parse_args "$@"
trap peer_cleanup EXIT

command -v lmp >/dev/null || { echo "lammps not installed (apt-get install lammps)" >&2; exit 3; }
[ "$scene" = floor ] || { echo "run_lammps.sh: only --scene floor (LAMMPS has no mesh walls)" >&2; exit 2; }

# LAMMPS' wiggle is z = A - A cos(2 pi t / T): a quarter period, untimed, brings it to the
# scene's phase (z = A sin, shifted up by A)
preroll_steps=$(awk -v T="$period_s" -v dt="$dt_s" 'BEGIN { printf "%d", T / 4 / dt + 0.5 }')
read -r e_tsuji x_gamma_t wall_youngs_pa wall_kt_pa <<<"$(${MAKE_SCENE} lammps-law |
  sed -E 's/[a-z_]+=//g')"

peer_common_vars
results="$work/results.txt"
: > "$results"
for rep in $(seq 1 "$reps"); do
  ${MAKE_SCENE} bed --scale "$scale" --seed $((seed + rep - 1)) --out "$work/bed.data" >/dev/null
  log="$work/log.${scene}.${rep}"
  ( cd "$work" && peer_launch lmp -nocite -in "${PEERS_DIR}/lammps/floor.lammps" -log "$log" \
      -screen none \
      "${common_vars[@]}" -var deck_dir "${PEERS_DIR}/lammps" \
      -var e_tsuji "$e_tsuji" -var x_gamma_t "$x_gamma_t" \
      -var wall_youngs_pa "$wall_youngs_pa" -var wall_kt_pa "$wall_kt_pa" \
      -var preroll_steps "$preroll_steps" \
      -var dump_file "settled.${rep}.dump" -var cpu_file "cpu.${rep}.txt" ) ||
    { echo "lmp failed; log: $log" >&2; keep=1; tail -20 "$log" >&2; exit 1; }
  peer_result lammps "$log" "$rep" "$work/cpu.${rep}.txt" | tee -a "$results"
done
if [ "$reps" -gt 1 ]; then peer_summary < "$results"; fi
