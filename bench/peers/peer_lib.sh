# Shared by run_liggghts.sh and run_lammps.sh (sourced, not run): options, scene files,
# log parsing and the result line. Both peers print "Loop time of W on P procs for N steps
# with M atoms" after each run; only the run between TIMED_BEGIN and TIMED_END is timed.

PEERS_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
MAKE_SCENE="python3 ${PEERS_DIR}/make_scene.py"

# scene defaults (DESIGN.md): F = 28 Hz, A = 1.5 mm, dt = 1e-5 s, 0.2 s timed
scene=floor ranks=1 scale=1 reps=1 timed_s=0.2 dt_s=1e-5 column=static seed=1
frequency_hz=28 amplitude_m=1.5e-3
settle_min_s=0.3 settle_chunk_s=0.05 settle_max_s=1.0 settle_ke_j=1e-9
work="" keep=0 bed_data=""

peer_usage() {
  cat <<EOF
usage: $(basename "$0") [options]
  --scene floor|plate   solid vibrating floor, or the plate-sieve STL (LIGGGHTS only)  [floor]
  --ranks N             MPI ranks (mpirun when N > 1)                                   [1]
  --scale K             K x 844 particles, column area x K (1, 10, 100)                 [1]
  --reps R              independent runs (settle + timed each); median + min lines follow [1]
  --timed-s T           simulated seconds of vibration that are timed                   [0.2]
  --dt-s DT             time step                                                       [1e-5]
  --column static|moving  column wall standing still, or vibrating with the floor       [static]
  --seed S              seed of the random initial bed                                  [1]
  --settle-min-s S      settling: at least S, then 0.05 s chunks until KE/particle < ${settle_ke_j} J,
  --settle-max-s S      at most S                                                       [0.3, 1.0]
  --bed DATA            vibrate this read_data bed as it is (no settling; e.g. sievelab's bed
                        from make_scene.py from-sievelab) instead of settling a random one
  --work DIR            keep decks' inputs and logs in DIR (default: a temporary dir, removed)
EOF
}

peer_parse_args() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --scene) scene="$2"; shift 2 ;;
      --ranks) ranks="$2"; shift 2 ;;
      --scale) scale="$2"; shift 2 ;;
      --reps) reps="$2"; shift 2 ;;
      --timed-s) timed_s="$2"; shift 2 ;;
      --dt-s) dt_s="$2"; shift 2 ;;
      --column) column="$2"; shift 2 ;;
      --seed) seed="$2"; shift 2 ;;
      --settle-min-s) settle_min_s="$2"; shift 2 ;;
      --settle-max-s) settle_max_s="$2"; shift 2 ;;
      --bed) bed_data="$(realpath "$2")"; shift 2 ;;
      --work) work="$2"; keep=1; shift 2 ;;
      -h|--help) peer_usage; exit 0 ;;
      *) echo "$(basename "$0"): unknown option '$1'" >&2; peer_usage >&2; exit 2 ;;
    esac
  done
  case "$column" in static) column_moving=0 ;; moving) column_moving=1 ;;
    *) echo "--column must be static or moving" >&2; exit 2 ;; esac
  if [ -z "$work" ]; then work="$(mktemp -d /tmp/sievelab-peer.XXXXXX)"; fi
  mkdir -p "$work"
  # derived step counts (awk: integer rounding of floating ratios)
  steps_of() { awk -v s="$1" -v dt="$dt_s" 'BEGIN { printf "%d", s / dt + 0.5 }'; }
  timed_steps=$(steps_of "$timed_s")
  settle_min_steps=$(steps_of "$settle_min_s")
  # a given bed is already at rest: settle.in runs 0 steps and stops at its first check
  if [ -n "$bed_data" ]; then settle_min_steps=0 settle_ke_j=1e300; fi
  settle_chunk_steps=$(steps_of "$settle_chunk_s")
  settle_max_chunks=$(awk -v a="$settle_min_s" -v b="$settle_max_s" -v c="$settle_chunk_s" \
    'BEGIN { n = int((b - a) / c + 0.5); print (n < 1 ? 1 : n) }')
  period_s=$(awk -v f="$frequency_hz" 'BEGIN { printf "%.15g", 1.0 / f }')
  # thermo output ~20 times in the timed run (the plate's particle count is averaged on it)
  thermo_steps=$(( timed_steps / 20 > 0 ? timed_steps / 20 : 1 ))
  read -r n_particles column_radius_m <<<"$(${MAKE_SCENE} info --scale "$scale" |
    sed -E 's/^n=([0-9]+) radius_m=([0-9.e+-]+).*/\1 \2/')"
}

# the -var arguments every deck takes (scene, motion, settling), in the array common_vars
peer_common_vars() {
  common_vars=(-var data bed.data
    -var column_radius_m "$column_radius_m" -var column_moving "$column_moving"
    -var dt_s "$dt_s" -var amplitude_m "$amplitude_m" -var period_s "$period_s"
    -var timed_steps "$timed_steps" -var thermo_steps "$thermo_steps"
    -var settle_min_steps "$settle_min_steps" -var settle_chunk_steps "$settle_chunk_steps"
    -var settle_max_chunks "$settle_max_chunks" -var settle_ke_j "$settle_ke_j")
}

# launch CMD... on $ranks ranks. Open MPI busy-polls while a rank waits; on this shared
# 2-core machine that turns any other job into a many-fold slowdown, so ranks yield when
# idle (mpi_yield_when_idle), and are not bound to cores.
peer_launch() {
  if [ "$ranks" -gt 1 ]; then
    mpirun --allow-run-as-root --bind-to none --mca mpi_yield_when_idle 1 -np "$ranks" "$@"
  else
    "$@"
  fi
}

# peer_result PEER LOG RUN_LABEL CPU_FILE: print the machine-readable line of one run
# (CPU_FILE: cpu_mark.sh's two marks around the timed run, rank 0's CPU seconds)
peer_result() {
  local peer="$1" log="$2" label="$3" cpu_file="$4"
  local load1 cpu_s
  load1=$(cut -d' ' -f1 /proc/loadavg)
  cpu_s=$(awk 'NR == 1 { a = $1 } NR == 2 { printf "%.3f", $1 - a }' "$cpu_file" 2>/dev/null || true)
  awk -v peer="$peer" -v scene="$scene" -v ranks="$ranks" -v column="$column" \
      -v dt="$dt_s" -v label="$label" -v load1="$load1" -v scale="$scale" -v cpu="${cpu_s:-0}" '
    /^SETTLED/ { for (i = 2; i <= NF; i++) { split($i, kv, "="); settled[kv[1]] = kv[2] } }
    /^TIMED_BEGIN/ { timed = 1; nsamples = 0; atom_sum = 0; next }
    /^TIMED_END/ { timed = 0 }
    timed && /^ *Step +Time +Atoms/ { header = 1; next }
    timed && header && $1 ~ /^[0-9]+$/ && NF >= 3 { atom_sum += $3; nsamples++ }
    timed && /^Loop time of/ { wall = $4; steps = $9; atoms_end = $12; header = 0 }
    /^VIBRATED/ { for (i = 2; i <= NF; i++) { split($i, kv, "="); vib[kv[1]] = kv[2] } }
    END {
      if (wall == "" || steps == 0) { print "peer=" peer " error=no_timed_run"; exit 1 }
      mean_atoms = nsamples > 0 ? atom_sum / nsamples : atoms_end
      printf "peer=%s scene=%s n=%s scale=%s ranks=%s column=%s steps=%d dt_s=%g wall_s=%.4f " \
             "particle_steps_per_s=%.4g realtime_factor=%.4f mean_height_m=%.5f " \
             "contacts_per_particle=%.3f settled_t_s=%s n_end=%d cpu_s=%s " \
             "particle_steps_per_cpu_s=%.4g load1=%s%s\n",
        peer, scene, settled["atoms"], scale, ranks, column, steps, dt, wall,
        mean_atoms * steps / wall, steps * dt / wall, settled["mean_height_m"],
        settled["contacts_per_particle"], settled["t_s"], atoms_end, cpu,
        (cpu > 0 ? mean_atoms * steps / cpu : 0), load1, label == "" ? "" : " run=" label
    }' "$log"
}

# peer_summary: read result lines on stdin, print the line whose wall_s is the median and
# the one whose wall_s is the least, tagged stat=median_of_R / stat=min_of_R. On a shared
# machine other jobs only ever add time, so the least is the best estimate of the code's own
# speed; the median is the typical run.
peer_summary() {
  awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^wall_s=/) { split($i, kv, "="); w[NR] = kv[2] }
         line[NR] = $0 }
       END {
         n = NR; for (i = 1; i <= n; i++) idx[i] = i
         for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
           if (w[idx[j]] < w[idx[i]]) { t = idx[i]; idx[i] = idx[j]; idx[j] = t }
         m = line[idx[int((n + 1) / 2)]]; sub(/ run=[^ ]*/, "", m)
         print m " stat=median_of_" n
         m = line[idx[1]]; sub(/ run=[^ ]*/, "", m)
         print m " stat=min_of_" n
       }'
}

peer_cleanup() {
  if [ "$keep" = 0 ]; then rm -rf "$work"; fi
}
