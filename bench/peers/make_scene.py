#!/usr/bin/env python3
"""Geometry and initial bed for the peer benchmark (LIGGGHTS / LAMMPS decks).

One generator serves both peers so that they start from the same particles:

  make_scene.py bed    --scale K --seed S --out bed.data      # read_data file (both codes)
  make_scene.py floor  --radius-m R --out floor.stl           # flat floor at z = 0, normal +z
  make_scene.py column --radius-m R --z0-m Z0 --z1-m Z1 --out column.stl
  make_scene.py plate  --radius-m R --out plate.stl           # square-hole plate sieve
  make_scene.py info   --scale K                              # column radius, counts, box
  make_scene.py lammps-law                                    # LAMMPS args matching LIGGGHTS
  make_scene.py dump-to-toml --dump settled.1.dump --out bed.toml  # [[particle]] for sievelab
  make_scene.py from-sievelab --bed settled-bed-x1.txt --out bed.data  # sievelab's settled bed, read_data
  make_scene.py bed-to-toml --bed woven-bed-x100.txt --out bed.toml    # the same as [[particle]] tables

The scene is DESIGN.md's: 563 x 10.5 mm + 281 x 7 mm glass spheres (2550 kg/m3) in a
cylinder of diameter 0.20 m. --scale K multiplies both counts by K and the column's area by
K (radius by sqrt K), so the bed keeps its height. Particles are placed by random
sequential addition without overlap (a cell grid keeps it O(N)) at a volume fraction of
about 0.2, large and small shuffled ("random" arrangement), at rest; the codes then let
them fall and settle.

Pure standard library: the machine has no numpy and this must not need one.
"""
import argparse
import math
import random
import sys

DENSITY_KGPM3 = 2550.0
LARGE_DIAMETER_M = 10.5e-3
SMALL_DIAMETER_M = 7.0e-3
LARGE_COUNT = 563
SMALL_COUNT = 281
COLUMN_RADIUS_M = 0.10
COLUMN_HEIGHT_M = 0.15
# Plate sieve (DESIGN.md "mesh"): aperture w, bar (wire) gauge d_m, pitch w + d_m.
APERTURE_M = 8.5e-3
BAR_M = 2.125e-3
PITCH_M = APERTURE_M + BAR_M
# Gap between the inserted particles and every wall, so no contact exists at t = 0.
WALL_GAP_M = 1.0e-3
INSERT_VOLUME_FRACTION = 0.2


def column_radius_m(scale):
    """Radius of the column whose area is `scale` times the paper's (same bed height)."""
    return COLUMN_RADIUS_M * math.sqrt(scale)


def box_bounds(scale, z_lo_m=-0.05, z_hi_m=COLUMN_HEIGHT_M + 0.02):
    """Simulation box: the column plus a margin (meshes must stay inside while moving)."""
    half_m = column_radius_m(scale) + 0.01
    return (-half_m, half_m, -half_m, half_m, z_lo_m, z_hi_m)


def random_bed(scale, seed, z_floor_m):
    """Non-overlapping random spheres in the column, above z_floor_m.

    Returns [(diameter_m, x, y, z)], large and small in a shuffled order. Random sequential
    addition with a uniform grid of cell size = the large diameter, so each trial checks
    the 27 neighbouring cells only.
    """
    rng = random.Random(seed)
    diameters = [LARGE_DIAMETER_M] * (LARGE_COUNT * scale) + [SMALL_DIAMETER_M] * (SMALL_COUNT * scale)
    rng.shuffle(diameters)
    solid_m3 = sum(math.pi / 6.0 * d ** 3 for d in diameters)
    r_in_m = column_radius_m(scale) - WALL_GAP_M
    height_m = solid_m3 / (INSERT_VOLUME_FRACTION * math.pi * (r_in_m - LARGE_DIAMETER_M / 2) ** 2)
    z_lo_m = z_floor_m + WALL_GAP_M
    z_hi_m = z_lo_m + height_m + LARGE_DIAMETER_M
    if z_hi_m > COLUMN_HEIGHT_M - WALL_GAP_M:
        sys.exit(f"make_scene: bed of {len(diameters)} does not fit below the column top")
    cell_m = LARGE_DIAMETER_M
    grid = {}
    placed = []
    for d in diameters:
        r = d / 2.0
        for _attempt in range(100000):
            # uniform in the disc of radius r_in - r, uniform in z
            rho = (r_in_m - r) * math.sqrt(rng.random())
            phi = 2.0 * math.pi * rng.random()
            x, y = rho * math.cos(phi), rho * math.sin(phi)
            z = z_lo_m + r + (z_hi_m - z_lo_m - 2 * r) * rng.random()
            ci, cj, ck = int(math.floor(x / cell_m)), int(math.floor(y / cell_m)), int(math.floor(z / cell_m))
            if not _overlaps(grid, placed, ci, cj, ck, x, y, z, r):
                grid.setdefault((ci, cj, ck), []).append(len(placed))
                placed.append((d, x, y, z))
                break
        else:
            sys.exit("make_scene: could not place a particle without overlap")
    return placed


def _overlaps(grid, placed, ci, cj, ck, x, y, z, r):
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            for dk in (-1, 0, 1):
                for idx in grid.get((ci + di, cj + dj, ck + dk), ()):
                    d2, x2, y2, z2 = placed[idx]
                    reach = r + d2 / 2.0
                    if (x - x2) ** 2 + (y - y2) ** 2 + (z - z2) ** 2 < reach * reach:
                        return True
    return False


def write_data_header(out, title, count, scale):
    """The read_data header up to the Atoms section: counts, two atom types, the box."""
    xlo, xhi, ylo, yhi, zlo, zhi = box_bounds(scale)
    out.write(f"{title}\n\n{count} atoms\n2 atom types\n\n")
    out.write(f"{xlo:.6f} {xhi:.6f} xlo xhi\n{ylo:.6f} {yhi:.6f} ylo yhi\n{zlo:.6f} {zhi:.6f} zlo zhi\n\n")
    out.write("Atoms\n\n")


def write_data(path, scale, bed):
    """LAMMPS/LIGGGHTS read_data file, atom style sphere/granular:
    'id type diameter density x y z'. Type 1 = glass; type 2 = the walls' material
    (LIGGGHTS takes wall properties per atom type, so the box declares two types)."""
    with open(path, "w") as out:
        write_data_header(out, f"sievelab peer bench bed: {len(bed)} glass spheres, scale {scale}", len(bed), scale)
        for i, (d, x, y, z) in enumerate(bed, start=1):
            out.write(f"{i} 1 {d:.6e} {DENSITY_KGPM3:.1f} {x:.9f} {y:.9f} {z:.9f}\n")


class Stl:
    """ASCII STL writer (LIGGGHTS fix mesh/surface reads ASCII STL only)."""

    def __init__(self, name):
        self.name = name
        self.facets = []

    def tri(self, a, b, c, facing):
        """Triangle a-b-c, its vertex order flipped if needed so that its normal (right-hand
        rule) points along `facing`, the side particles come from."""
        ux, uy, uz = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
        vx, vy, vz = (c[0] - a[0], c[1] - a[1], c[2] - a[2])
        n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
        if n[0] * facing[0] + n[1] * facing[1] + n[2] * facing[2] < 0:
            b, c, n = c, b, (-n[0], -n[1], -n[2])
        norm = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
        self.facets.append(((n[0] / norm, n[1] / norm, n[2] / norm), a, b, c))

    def quad(self, a, b, c, d, facing):
        """Planar quad a-b-c-d (its corners in order around it) as two triangles."""
        self.tri(a, b, c, facing)
        self.tri(a, c, d, facing)

    def write(self, path):
        with open(path, "w") as out:
            out.write(f"solid {self.name}\n")
            for n, a, b, c in self.facets:
                out.write(f"  facet normal {n[0]:.6e} {n[1]:.6e} {n[2]:.6e}\n    outer loop\n")
                for v in (a, b, c):
                    out.write(f"      vertex {v[0]:.9e} {v[1]:.9e} {v[2]:.9e}\n")
                out.write("    endloop\n  endfacet\n")
            out.write(f"endsolid {self.name}\n")
        return len(self.facets)


def floor_stl(radius_m, tiles=2):
    """Square floor at z = 0 covering the column, normal +z, tiled so that the mesh
    spreads over the processors' sub-domains."""
    stl = Stl("floor")
    half = radius_m + 0.005
    step = 2.0 * half / tiles
    for i in range(tiles):
        for j in range(tiles):
            x0, y0 = -half + i * step, -half + j * step
            stl.quad((x0, y0, 0.0), (x0 + step, y0, 0.0), (x0 + step, y0 + step, 0.0), (x0, y0 + step, 0.0), (0, 0, 1))
    return stl


def column_stl(radius_m, z0_m, z1_m, rows=1, chord_m=0.01):
    """Polygonal cylinder wall (normals inward). At least 128 sides; chord <= chord_m past
    that. The faceting error r(1 - cos(pi/n)) stays below 0.04 mm for every scale."""
    sides = max(128, int(math.ceil(2 * math.pi * radius_m / chord_m)))
    # Circumscribe the polygon about the radius so that the flat faces' mid-lines are at
    # radius_m (a particle touching a face is where it would touch the cylinder).
    r_vertex = radius_m / math.cos(math.pi / sides)
    stl = Stl("column")
    for s in range(sides):
        a0, a1 = 2 * math.pi * s / sides, 2 * math.pi * (s + 1) / sides
        p0 = (r_vertex * math.cos(a0), r_vertex * math.sin(a0))
        p1 = (r_vertex * math.cos(a1), r_vertex * math.sin(a1))
        for k in range(rows):
            za = z0_m + (z1_m - z0_m) * k / rows
            zb = z0_m + (z1_m - z0_m) * (k + 1) / rows
            stl.quad((p0[0], p0[1], za), (p0[0], p0[1], zb), (p1[0], p1[1], zb), (p1[0], p1[1], za),
                     (-math.cos(a0 + math.pi / sides), -math.sin(a0 + math.pi / sides), 0))
    return stl


def plate_stl(radius_m):
    """Plate sieve of DESIGN.md: two sets of straight square bars (width = thickness = d_m)
    crossed in one plane, square holes w, pitch w + d_m; an aperture centred on the axis,
    mid-plane at z = 0 (top at +d_m/2). It spans the smallest square of whole bars that
    covers the column's circle. Every face is split on the bar/hole grid, so the
    triangulation is conforming (no T-junctions) and no two coplanar facets overlap."""
    half_d = BAR_M / 2.0
    # holes k = -n..n centred at k p; bars j = -n-1..n centred at (j + 1/2) p
    n = int(math.ceil((radius_m - PITCH_M / 2 - half_d) / PITCH_M))
    edges = []  # grid lines along one axis, with the kind of the strip that follows
    for j in range(-n - 1, n + 1):
        c = (j + 0.5) * PITCH_M
        edges.append(c - half_d)
        edges.append(c + half_d)
    # strips between consecutive edges: even index = bar, odd index = hole
    strips = [(edges[i], edges[i + 1], "bar" if i % 2 == 0 else "hole") for i in range(len(edges) - 1)]
    top, bot = half_d, -half_d
    stl = Stl("plate")
    for (x0, x1, kx) in strips:
        for (y0, y1, ky) in strips:
            if kx == "hole" and ky == "hole":
                # the four walls of the hole, facing into the hole
                stl.quad((x0, y0, bot), (x0, y0, top), (x0, y1, top), (x0, y1, bot), (1, 0, 0))  # -x wall
                stl.quad((x1, y1, bot), (x1, y1, top), (x1, y0, top), (x1, y0, bot), (-1, 0, 0))  # +x wall
                stl.quad((x1, y0, bot), (x1, y0, top), (x0, y0, top), (x0, y0, bot), (0, 1, 0))  # -y wall
                stl.quad((x0, y1, bot), (x0, y1, top), (x1, y1, top), (x1, y1, bot), (0, -1, 0))  # +y wall
                continue
            stl.quad((x0, y0, top), (x1, y0, top), (x1, y1, top), (x0, y1, top), (0, 0, 1))  # top
            stl.quad((x0, y0, bot), (x0, y1, bot), (x1, y1, bot), (x1, y0, bot), (0, 0, -1))  # bottom
    lo, hi = edges[0], edges[-1]
    for (a0, a1, _k) in strips:  # outer side faces, facing outward
        stl.quad((lo, a1, bot), (lo, a1, top), (lo, a0, top), (lo, a0, bot), (-1, 0, 0))
        stl.quad((hi, a0, bot), (hi, a0, top), (hi, a1, top), (hi, a1, bot), (1, 0, 0))
        stl.quad((a0, lo, bot), (a0, lo, top), (a1, lo, top), (a1, lo, bot), (0, -1, 0))
        stl.quad((a1, hi, bot), (a1, hi, top), (a0, hi, top), (a0, hi, bot), (0, 1, 0))
    return stl


def lammps_law(restitution=0.9, youngs_pa=6.68e7, poisson=0.3):
    """Arguments for LAMMPS' granular law that reproduce LIGGGHTS' hertz/history law.

    - e_tsuji: LIGGGHTS damps with gamma_n = 2 sqrt(5/6) |beta| sqrt(2 E* a m*),
      beta = ln e / sqrt(ln^2 e + pi^2); LAMMPS' tsuji with eta_n = alpha(e') sqrt(m* 4/3 E* a),
      so alpha(e') = sqrt(5) |beta|; solved by bisection on Tsuji's polynomial.
    - x_gamma_t = sqrt(S_t / S_n) = sqrt(8 G* / 2 E*) = sqrt(2 (1 - nu) / (2 - nu)).
    - wall_youngs_pa: LAMMPS 29Sep2021 fix wall/gran hertz/material takes E* = E / (2 (1 - nu))
      (not 1 - nu^2; measured: a resting sphere's overlap), so it gets E / (1 + nu).
    - wall_kt_pa: its "mindlin NULL" stores 4 (2 - nu)(1 + nu) / E (= 1/G*) as k_t, so k_t is
      given explicitly as 8 G* = 2 E / ((2 - nu)(1 + nu)), the value pair granular derives.
    """
    beta = abs(math.log(restitution)) / math.sqrt(math.log(restitution) ** 2 + math.pi ** 2)
    target = math.sqrt(5.0) * beta

    def alpha(e):
        return (1.2728 - 4.2783 * e + 11.087 * e ** 2 - 22.348 * e ** 3 + 27.467 * e ** 4
                - 18.022 * e ** 5 + 4.8218 * e ** 6)

    lo, hi = 0.3, 1.0  # alpha decreases monotonically from ~0.6 to 0 on this interval
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if alpha(mid) > target else (lo, mid)
    x_gamma_t = math.sqrt(2.0 * (1.0 - poisson) / (2.0 - poisson))
    wall_youngs_pa = youngs_pa / (1.0 + poisson)
    wall_kt_pa = 2.0 * youngs_pa / ((2.0 - poisson) * (1.0 + poisson))
    return lo, x_gamma_t, wall_youngs_pa, wall_kt_pa


def dump_to_toml(dump_path, out_path):
    """A peer's settled state (write_dump custom: id type radius x y z vx vy vz omegax
    omegay omegaz) as
    sievelab [[particle]] tables (DESIGN.md), so sievelab can start from the same bed."""
    with open(dump_path) as f:
        lines = f.read().splitlines()
    head = next(i for i, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS"))
    cols = lines[head].split()[2:]
    rows = [dict(zip(cols, ln.split())) for ln in lines[head + 1:] if ln.strip()]
    rows.sort(key=lambda r: int(r["id"]))
    with open(out_path, "w") as out:
        out.write(f"# {len(rows)} particles settled by a peer code ({dump_path})\n")
        for r in rows:
            out.write("[[particle]]\n"
                      f"position_m = [{r['x']}, {r['y']}, {r['z']}]\n"
                      f"velocity_mps = [{r['vx']}, {r['vy']}, {r['vz']}]\n"
                      "angular_velocity_rps = [%s, %s, %s]\n"
                      % (r.get("omegax", "0"), r.get("omegay", "0"), r.get("omegaz", "0")) +
                      f"diameter_m = {2.0 * float(r['radius']):.6g}\n")
    return len(rows)


def read_sievelab_bed(path):
    """sievelab_step_probe --write-bed: one particle a line, 'x y z vx vy vz wx wy wz d' (SI)."""
    with open(path) as f:
        return [ln.split() for ln in f if ln.strip()]


def write_sievelab_data(path, scale, rows):
    """sievelab's settled bed as a read_data file of the peer decks (types as write_data's),
    with its velocities (atom style granular: 'id vx vy vz wx wy wz'), so LIGGGHTS vibrates
    the bed sievelab settled."""
    with open(path, "w") as out:
        write_data_header(out, f"sievelab-settled bench bed: {len(rows)} glass spheres, scale {scale}", len(rows), scale)
        for i, r in enumerate(rows, start=1):
            out.write(f"{i} 1 {r[9]} {DENSITY_KGPM3:.1f} {r[0]} {r[1]} {r[2]}\n")
        out.write("\nVelocities\n\n")
        for i, r in enumerate(rows, start=1):
            out.write(f"{i} {' '.join(r[3:9])}\n")
    return len(rows)


def sievelab_bed_to_toml(path, rows):
    """sievelab's bed as [[particle]] tables (DESIGN.md), for a `sievelab run` of that bed."""
    with open(path, "w") as out:
        out.write(f"# {len(rows)} particles settled by sievelab_step_probe\n")
        for r in rows:
            out.write(f"[[particle]]\nposition_m = [{r[0]}, {r[1]}, {r[2]}]\n"
                      f"velocity_mps = [{r[3]}, {r[4]}, {r[5]}]\n"
                      f"angular_velocity_rps = [{r[6]}, {r[7]}, {r[8]}]\ndiameter_m = {r[9]}\n")
    return len(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["bed", "floor", "column", "plate", "info", "lammps-law",
                                     "dump-to-toml", "from-sievelab", "bed-to-toml"])
    ap.add_argument("--scale", type=int, default=1, help="particle-count multiplier K (column area x K)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--radius-m", type=float, default=None, help="column radius (default: from --scale)")
    ap.add_argument("--z-floor-m", type=float, default=0.0, help="bed: lowest surface the bed rests on")
    ap.add_argument("--z0-m", type=float, default=0.0)
    ap.add_argument("--z1-m", type=float, default=COLUMN_HEIGHT_M)
    ap.add_argument("--rows", type=int, default=1, help="column: rows of facets along z")
    ap.add_argument("--tiles", type=int, default=2, help="floor: squares per side")
    ap.add_argument("--dump", default=None, help="dump-to-toml: the peer's settled.N.dump")
    ap.add_argument("--bed", default=None, help="from-sievelab, bed-to-toml: sievelab_step_probe --write-bed file")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    radius_m = a.radius_m if a.radius_m is not None else column_radius_m(a.scale)
    if a.what == "info":
        xlo, xhi, ylo, yhi, zlo, zhi = box_bounds(a.scale)
        print(f"n={(LARGE_COUNT + SMALL_COUNT) * a.scale} radius_m={radius_m:.6f} "
              f"box={xlo:.6f},{xhi:.6f},{ylo:.6f},{yhi:.6f},{zlo:.6f},{zhi:.6f}")
        return
    if a.what == "lammps-law":
        print("e_tsuji=%.12g x_gamma_t=%.12g wall_youngs_pa=%.12g wall_kt_pa=%.12g" % lammps_law())
        return
    if a.out is None:
        ap.error("--out is required")
    if a.what == "dump-to-toml":
        print(f"dump-to-toml: {dump_to_toml(a.dump, a.out)} particles -> {a.out}")
        return
    if a.what == "from-sievelab":
        print(f"from-sievelab: {write_sievelab_data(a.out, a.scale, read_sievelab_bed(a.bed))} particles -> {a.out}")
        return
    if a.what == "bed-to-toml":
        print(f"bed-to-toml: {sievelab_bed_to_toml(a.out, read_sievelab_bed(a.bed))} particles -> {a.out}")
        return
    if a.what == "bed":
        bed = random_bed(a.scale, a.seed, a.z_floor_m)
        write_data(a.out, a.scale, bed)
        print(f"bed: {len(bed)} particles -> {a.out}")
        return
    stl = {"floor": lambda: floor_stl(radius_m, tiles=a.tiles),
           "column": lambda: column_stl(radius_m, a.z0_m, a.z1_m, rows=a.rows),
           "plate": lambda: plate_stl(radius_m)}[a.what]()
    count = stl.write(a.out)
    print(f"{a.what}: {count} triangles -> {a.out}")


if __name__ == "__main__":
    main()
