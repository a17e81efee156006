#!/bin/sh
# cpu_mark.sh FILE: append the CPU seconds (user + system) used so far by the peer process
# (the nearest ancestor named liggghts or lmp) to FILE. The decks call it through "shell"
# before and after the timed run: on a machine shared with other jobs, CPU time is far
# steadier than wall time (a descheduled process accrues none).
pid=$$
while [ "$pid" -gt 1 ]; do
  comm=$(cat "/proc/$pid/comm" 2>/dev/null || echo)
  case "$comm" in liggghts|lmp|lmp_*) break ;; esac
  pid=$(awk '{ print $4 }' "/proc/$pid/stat")
done
# fields 14, 15 of /proc/PID/stat: utime, stime in clock ticks (after the "(comm)" field)
sed -E 's/^.*\) //' "/proc/$pid/stat" |
  awk -v hz="$(getconf CLK_TCK)" '{ printf "%.3f\n", ($12 + $13) / hz }' >> "$1"
