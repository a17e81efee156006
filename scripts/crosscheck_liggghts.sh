#!/usr/bin/env bash
# Cross-check of sievelab against LIGGGHTS 3.8 on one small scene (issue 9): for each seed the
# scene runs in sievelab (`sievelab run`) and, exported by `sievelab export liggghts` (the same
# t = 0 bed, contact parameters, meshes, vibration), in LIGGGHTS. Writes the seed-mean residue
# curves and their seed-to-seed standard deviation, and the wall times of both codes.
# Usage: scripts/crosscheck_liggghts.sh [--sievelab BIN] [--seeds "1 2 3"] [--work DIR]
#        [--out-csv FILE] [--scene SCENE] [--set KEY=VALUE ...]   (extra --set go to both codes)
# Default scene: 200 spheres (67 small, 133 large), plate mesh, 28 Hz, 1.5 mm, 0.3 s; --scene
# takes a scene file or a preset instead (e.g. fig10_0.9w_1.1w --set mesh.kind=plate).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${SIEVELAB:-$here/build/app/sievelab}"
seeds="1 2 3"
work="$(mktemp -d /tmp/crosscheck.XXXXXX)"
out_csv="$here/docs/results/crosscheck_liggghts.csv"
extra=()
scene=""
while [ $# -gt 0 ]; do
  case "$1" in
    --sievelab) bin="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --out-csv) out_csv="$2"; shift 2 ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    --scene) scene="$2"; shift 2 ;;
    *) echo "crosscheck_liggghts: unknown argument $1" >&2; exit 2 ;;
  esac
done
command -v liggghts >/dev/null || { echo "crosscheck_liggghts: liggghts not on PATH" >&2; exit 2; }
mkdir -p "$work"
if [ -z "$scene" ]; then
scene="$work/crosscheck.toml"
cat > "$scene" <<'TOML'
name = "crosscheck_plate_200"
[time]
dt_s = 1e-5
duration_s = 0.3
[output]
every_s = 0.01
[mesh]
kind = "plate"
[vibration]
frequency_hz = 28
amplitude_m = 1.5e-3
[particles]
small_count = 67
large_count = 133
TOML
fi
times="$work/wall_times.txt"; : > "$times"
for s in $seeds; do
  sets=(--set "particles.seed=$s" "${extra[@]}")
  t0=$(date +%s.%N)
  "$bin" run "$scene" "${sets[@]}" --out "$work/sievelab_$s" --force -q
  t1=$(date +%s.%N)
  "$bin" export liggghts "$scene" "${sets[@]}" --out "$work/liggghts_$s" >/dev/null
  (cd "$work/liggghts_$s" && liggghts -in in.sievelab > run.log 2>&1)
  t2=$(date +%s.%N)
  loop=$(awk '/^Loop time of/ {print $4}' "$work/liggghts_$s/run.log" | tail -1)
  sl_wall=$(python3 -c "import json;print(json.load(open('$work/sievelab_$s/summary.json')).get('wall_time_s',''))" 2>/dev/null || true)
  echo "seed=$s sievelab_run_wall_s=$(echo "$t1 - $t0" | bc) sievelab_summary_wall_s=$sl_wall liggghts_loop_s=$loop liggghts_total_wall_s=$(echo "$t2 - $t1" | bc)" | tee -a "$times"
done
python3 "$here/scripts/crosscheck_summary.py" "$work" "$out_csv" $seeds
