#!/usr/bin/env bash
# Contact-law parity of the two peer decks (and against Hertz theory), one particle or two:
# restitution of a normal impact on the floor, the Hertz overlap of a sphere resting on it,
# an oblique impact on the floor (friction, spin) and an oblique particle/particle impact.
# Prints one line per case: liggghts and lammps values, and theory where there is one.
#   bench/peers/check_contact.sh
set -euo pipefail
source "$(dirname "$0")/peer_lib.sh"
work="$(mktemp -d /tmp/sievelab-contact.XXXXXX)"
trap 'rm -rf "$work"' EXIT

r_m=5.25e-3
cat > "$work/one.data" <<DATA
one 10.5 mm sphere just touching the floor

1 atoms
2 atom types

-0.02 0.02 xlo xhi
-0.02 0.02 ylo yhi
-0.01 0.05 zlo zhi

Atoms

1 1 1.05e-2 2550.0 0.0 0.0 ${r_m}
DATA
cat > "$work/two.data" <<DATA
a 10.5 mm and a 7 mm sphere, 2 mm off-centre, 3.5 mm apart

2 atoms
2 atom types

-0.05 0.05 xlo xhi
-0.05 0.05 ylo yhi
-0.01 0.05 zlo zhi

Atoms

1 1 1.05e-2 2550.0 -0.006 0.0 0.02
2 1 7.0e-3 2550.0 0.006 0.002 0.02
DATA
${MAKE_SCENE} floor --radius-m 0.01 --tiles 1 --out "$work/floor.stl" >/dev/null
read -r e_tsuji x_gamma_t wall_youngs_pa wall_kt_pa <<<"$(${MAKE_SCENE} lammps-law | sed -E 's/[a-z_]+=//g')"

case_line() {  # case_line CODE CASE -> the CASE line's values
  local code="$1" c="$2" data=one.data
  [ "$c" = 4 ] && data=two.data
  if [ "$code" = liggghts ]; then
    (cd "$work" && liggghts -in "${PEERS_DIR}/liggghts/contact.liggghts" -log none \
      -var deck_dir "${PEERS_DIR}/liggghts" -var data "$data" -var case "$c" -var floor_stl floor.stl)
  else
    (cd "$work" && lmp -nocite -in "${PEERS_DIR}/lammps/contact.lammps" -log none \
      -var deck_dir "${PEERS_DIR}/lammps" -var data "$data" -var case "$c" \
      -var e_tsuji "$e_tsuji" -var x_gamma_t "$x_gamma_t" \
      -var wall_youngs_pa "$wall_youngs_pa" -var wall_kt_pa "$wall_kt_pa")
  fi | awk -v c="$c" '$1 == "CASE" && $2 == c { $1 = ""; $2 = ""; sub(/^ +/, ""); print }'
}

# Hertz, sphere on a wall of the same material: m g = 4/3 E* sqrt(R) d^1.5, E* = E / (2 (1 - nu^2))
theory_rest=$(awk -v r="$r_m" 'BEGIN { E = 6.68e7; nu = 0.3; m = 2550 * 3.14159265358979 / 6 * (2 * r) ^ 3
  Es = E / (2 * (1 - nu * nu)); d = (m * 9.81 / (4 / 3 * Es * sqrt(r))) ^ (2 / 3); printf "z_rest_m=%.9g", r - d }')
for c in 1 2 3 4; do
  theory="-"
  [ "$c" = 1 ] && theory="vz_after_mps=0.45 (e = 0.9)"
  [ "$c" = 2 ] && theory="$theory_rest"
  echo "case=$c liggghts: $(case_line liggghts "$c") | lammps: $(case_line lammps "$c") | theory: $theory"
done
