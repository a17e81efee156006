#!/usr/bin/env bash
# The LIGGGHTS side of the peer benchmark (issue 7): the bench scene in Debian's LIGGGHTS
# 3.8 (/usr/bin/liggghts), settled first, then timed_s of vibration at dt_s, timed by
# LIGGGHTS' own "Loop time" of that run alone. One result line per run, and median and min lines
# when --reps > 1. See bench/README-peers.md.
#   bench/peers/run_liggghts.sh                          # floor, 844 particles, 1 rank
#   bench/peers/run_liggghts.sh --ranks 2 --reps 3
#   bench/peers/run_liggghts.sh --scene plate --timed-s 0.02
#   bench/peers/run_liggghts.sh --scale 10 --column moving
#   bench/peers/run_liggghts.sh --bed sievelab-bed.data  # sievelab's settled bed, not settled again
# (Debian's LIGGGHTS 3.8 crashes with "-screen none": screen output goes to LOG.screen.)
set -euo pipefail
source "$(dirname "$0")/peer_lib.sh"
peer_parse_args "$@"
trap peer_cleanup EXIT

command -v liggghts >/dev/null || { echo "liggghts not installed (apt-get install liggghts)" >&2; exit 3; }
case "$scene" in floor|plate) ;; *) echo "--scene must be floor or plate" >&2; exit 2 ;; esac

bar_m=2.125e-3
plate_top_m=$(awk -v d="$bar_m" 'BEGIN { printf "%.9g", d / 2 }')
shutter_gap_m=1e-4
deck="${PEERS_DIR}/liggghts/${scene}.liggghts"

# scene files: the column (mesh, used when it moves), the floor or the plate
${MAKE_SCENE} column --scale "$scale" --z0-m="-${bar_m}" --out "$work/column.stl" >/dev/null
if [ "$scene" = floor ]; then
  ${MAKE_SCENE} floor --scale "$scale" --out "$work/floor.stl" >/dev/null
  z_bed_m=0.0
else
  ${MAKE_SCENE} plate --scale "$scale" --out "$work/plate.stl" >&2
  z_bed_m=$(awk -v t="$plate_top_m" -v g="$shutter_gap_m" 'BEGIN { printf "%.9g", t + g }')
fi

peer_common_vars
results="$work/results.txt"
: > "$results"
for rep in $(seq 1 "$reps"); do
  # each run its own bed (seed + rep - 1): independent repetitions
  if [ -n "$bed_data" ]; then
    cp "$bed_data" "$work/bed.data"
  else
    ${MAKE_SCENE} bed --scale "$scale" --seed $((seed + rep - 1)) --z-floor-m "$z_bed_m" \
      --out "$work/bed.data" >/dev/null
  fi
  log="$work/log.${scene}.${rep}"
  ( cd "$work" && peer_launch liggghts -in "$deck" -log "$log" \
      "${common_vars[@]}" -var deck_dir "${PEERS_DIR}/liggghts" \
      -var floor_stl floor.stl -var plate_stl plate.stl -var column_stl column.stl \
      -var plate_top_m "$plate_top_m" -var shutter_gap_m "$shutter_gap_m" \
      -var dump_file "settled.${rep}.dump" -var cpu_file "cpu.${rep}.txt" > "$log.screen" 2>&1 ) ||
    { echo "liggghts failed; log: $log" >&2; keep=1; tail -20 "$log" >&2; exit 1; }
  peer_result liggghts "$log" "$rep" "$work/cpu.${rep}.txt" | tee -a "$results"
done
if [ "$reps" -gt 1 ]; then peer_summary < "$results"; fi
