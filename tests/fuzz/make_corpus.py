#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets: tests/fuzz/corpus/<target>/seed-*.

Deterministic (fixed seeds); run it again after changing a decoder and commit the result:
    python3 tests/fuzz/make_corpus.py

Each target gets a few generic inputs (all zeros: every value at its default; all 0xff; random
bytes) and a few structured ones written with the decoders' layout (tests/fuzz/fuzz_input.hpp:
a value is a kind byte then its payload). The decoders are total, so a seed that drifts from the
layout after a decoder change still decodes to a valid, just different, input.
"""
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


class enc:
    """Writer mirroring fuzz::input."""

    def __init__(self):
        self.b = bytearray()

    def byte(self, x):
        self.b.append(x & 0xFF)
        return self

    def u16(self, x):
        self.b += struct.pack("<H", x & 0xFFFF)
        return self

    def u64(self, x):
        self.b += struct.pack("<Q", x & 0xFFFFFFFFFFFFFFFF)
        return self

    def flag(self, on):
        return self.byte(1 if on else 0)

    def no(self):  # chance(n) false
        return self.byte(0)

    def unit(self, x):  # unit(): u16 / 65535
        return self.u16(round(min(max(x, 0.0), 1.0) * 65535))

    def real(self, lo, hi, x):  # number(): kind 0, real(lo, hi)
        return self.byte(0).unit((x - lo) / (hi - lo))

    def raw(self, x):  # number(): kind 224, any double
        self.byte(224)
        self.b += struct.pack("<d", x)
        return self

    def special(self, i):  # number(): kind 192, special table entry i
        return self.byte(192).byte(i)


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed-" + name), "wb") as f:
        f.write(bytes(data))


def generic(target, seed):
    rng = random.Random(seed)
    write(target, "zeros-64", bytes(64))
    write(target, "ff-64", b"\xff" * 64)
    for n in (48, 256, 1024):
        write(target, "random-%d" % n, bytes(rng.randrange(256) for _ in range(n)))


# --- fuzz_pca: [Dim selector][d][n][offset?][spread?][offset d][dir d][points][box..][window] ---
def pca_seed(dim_sel, d, points, window=None, huge=False):
    e = enc().byte(dim_sel)
    if dim_sel in (0, 1):
        e.byte(d - 1)  # in_range(1, 6)
    e.byte(len(points))
    e.flag(False).flag(False)  # offset 0, spread 1
    for _ in range(2 * d):  # offset and direction coordinates
        e.real(-1, 1, 0.5)
    for p in points:
        if p == "dup":
            e.byte(0).byte(0)
        elif p[0] == "line":
            e.byte(1).real(-1, 1, p[1])
        else:
            e.byte(5)
            for x in p:
                if huge:
                    e.raw(x)
                else:
                    e.real(-1, 1, x)
    e.no().byte(0).u16(20000)  # half_width_sigmas
    e.no().byte(0).u16(30000)  # min_half_width
    e.u64(1)
    if window is None:
        e.flag(True)
    else:
        e.flag(False).byte(window - 1)
    for _ in range(2):  # the two running sets' boxes
        e.no().byte(0).u16(20000).no().byte(0).u16(30000).u64(2)
    return e.b


def make_pca():
    generic("fuzz_pca", 1)
    rng = random.Random(11)
    write("fuzz_pca", "3d-cloud", pca_seed(3, 3, [[rng.uniform(-1, 1) for _ in range(3)] for _ in range(12)]))
    write("fuzz_pca", "2d-collinear", pca_seed(2, 2, [("line", t / 5) for t in range(-5, 6)]))
    write("fuzz_pca", "dyn4-duplicates-window", pca_seed(0, 4, [[0.25, -0.5, 0.75, 0.0]] + ["dup"] * 9, window=4))
    write("fuzz_pca", "dyn2-huge", pca_seed(0, 2, [[1e300, -1e300], [-1e300, 1e300], [1e154, 3.0], [1e-310, 0.0]], huge=True))
    write("fuzz_pca", "3d-too-few", pca_seed(3, 3, [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]))


# --- fuzz_neighbors: [Q selector][dim][ops] op = [kind][point][k or r] -------------------------
def grid_point(e, coords):
    for x in coords:  # coordinate(): kind 0 = grid of halves, value byte % 17 - 8
        e.byte(0).byte(int(round(2 * x)) + 8)


def make_neighbors():
    generic("fuzz_neighbors", 2)
    # 3-D: a 3x3x3 grid, then queries on grid points with radii = stored distances, and k ties.
    e = enc().byte(2).byte(79)  # Vector3d, 80 operations
    for i in range(3):
        for j in range(3):
            for k in range(3):
                e.byte(0).byte(5)  # add, fresh point
                grid_point(e, (i * 0.5, j * 0.5, k * 0.5))
    for t in range(26):
        if t % 2 == 0:
            e.byte(4).byte(0).byte(t)  # k_nearest of a stored point
            e.byte(0).byte(t % 13)  # k
        else:
            e.byte(6).byte(5)  # within_radius of a fresh grid point
            grid_point(e, (0.5, 0.5, (t % 3) * 0.5))
            e.byte(t % 4).byte(t)  # r = distance to stored point t (or one ulp off it)
            if t % 4 == 3:
                e.flag(t % 8 == 3)  # the ulp up or down
    write("fuzz_neighbors", "grid3-ties", e.b)
    # dynamic 2-D with duplicates, a NaN, a wrong dimension, r = 0, r = inf, r < 0.
    e = enc().byte(0).byte(1)  # VectorXd, dim 2
    e.byte(20)
    e.byte(0).byte(5)
    grid_point(e, (1, 1))
    for _ in range(4):
        e.byte(0).byte(0).byte(0)  # duplicates of point 0
    e.byte(0).byte(5).byte(5).special(4).byte(0).byte(8)  # (NaN, 0)
    e.byte(0).byte(3).byte(3).byte(0).byte(8).byte(0).byte(8).byte(0).byte(8)  # 3-D point
    e.byte(6).byte(0).byte(0).byte(6)  # r = 0 at a stored point
    e.byte(6).byte(0).byte(0).byte(7)  # r = inf
    e.byte(6).byte(0).byte(0).byte(5).real(-1, 6, -0.5)  # r < 0
    e.byte(4).byte(0).byte(0).byte(7).byte(1)  # k = SIZE_MAX
    write("fuzz_neighbors", "dyn2-duplicates-bad", e.b)


# --- fuzz_regions: [Dim selector][(chance 0-D)][d][region][parameters][seed] -------------------
def make_regions():
    generic("fuzz_regions", 3)
    # projected ball 3-D, radius 0.5
    e = enc().byte(3).byte(0)
    for x in (0.1, -0.2, 0.3):
        e.real(-2, 2, x)
    e.real(0, 1.5, 0.5).u64(7).flag(False)
    write("fuzz_regions", "ball3", e.b)
    # projected ball through a projection (dynamic 4-D), lift failing 1/4 of the time
    e = enc().byte(0).no().byte(3).byte(0)
    for x in (0.5, 0.5, 1.0, -1.0):
        e.real(-2, 2, x)
    e.real(0, 1.5, 0.25).u64(8).flag(True).flag(True)
    write("fuzz_regions", "ball4-projected", e.b)
    # box_region 2-D, one flat coordinate
    e = enc().byte(2).byte(1)
    e.real(-2, 2, -1.0).real(-2, 2, 0.5)
    e.byte(2).real(0, 3, 2.0).byte(0)
    e.u64(9)
    write("fuzz_regions", "box2-flat", e.b)
    # pca_box 3-D with a QR rotation
    e = enc().byte(3).byte(2)
    for x in (0.0, 1.0, -1.0):
        e.real(-2, 2, x)
    e.byte(3)
    rng = random.Random(5)
    for _ in range(9):
        e.unit(rng.random())
    for h in (0.5, 0.01, 1.0):
        e.real(1e-3, 2.0, h)
    e.u64(10)
    write("fuzz_regions", "pca-box3-rotated", e.b)


# --- fuzz_planner: [D][obstacles][parameters][strategy][start][goal][seed] -----------------------
def planner_seed(D, discs, start, goal, max_samples=100, resolution=0.02, verify=True, k=8,
                 max_samples_zero=False):
    e = enc().byte(0 if D == 2 else 1)
    e.byte(len(discs))
    for c, r in discs:
        for x in c:
            e.unit(x)
        e.unit(r / 0.4)
    e.no().unit((0.15 - 0.02) / 0.58)  # delta_r
    e.no().unit((0.05 - 0.01) / 0.29)  # delta_i
    e.flag(True)  # delta_g = 0
    e.no().byte(10)  # k_vs
    e.no().byte(1)  # k_ms
    e.no().no()  # count_free_vs, count_free_ms
    e.no().byte(9)  # draws_per_free 10
    e.no().byte(3)  # interpolated_samples
    e.no().byte(1).unit(0.1)  # connect_query_probability
    e.no().byte(7)  # sources
    if max_samples_zero:
        e.byte(255)
    else:
        e.no().flag(False).byte(max_samples - 1)
    e.no().byte(1).unit(0.2)  # goal_bias
    e.flag(True)  # restart: query distance
    e.no().no().unit((resolution - 0.01) / 0.09)
    e.flag(True)  # subdivision: resolution
    e.no()  # default cap
    e.flag(True)  # budget: checks
    if verify:
        e.no().byte(1).unit(1.0)  # verify_factor 10
    else:
        e.no().byte(0)  # verify_factor 1
    e.no().byte(k - 1)  # neighbours
    e.no()  # max_edge_length inf
    e.no()  # connect_same_component
    e.no().byte(99)  # max_dry_attempts 100
    e.flag(False)  # default box options
    e.no().flag(True)  # min_samples 0
    e.no().flag(True)  # window 0
    e.byte(255)  # start: coordinates in [0, 1]
    for x in start:
        e.unit(x)
    e.no().byte(255)  # goal: not the start; coordinates in [0, 1]
    for x in goal:
        e.unit(x)
    e.u64(1)
    return e.b


def make_planner():
    generic("fuzz_planner", 4)
    write("fuzz_planner", "2d-disc", planner_seed(2, [((0.5, 0.5), 0.3)], (0.1, 0.5), (0.9, 0.5)))
    write("fuzz_planner", "2d-two-discs-no-verify",
          planner_seed(2, [((0.35, 0.3), 0.25), ((0.65, 0.7), 0.25)], (0.1, 0.1), (0.9, 0.9), verify=False))
    write("fuzz_planner", "3d-spheres",
          planner_seed(3, [((0.5, 0.5, 0.5), 0.3), ((0.2, 0.8, 0.5), 0.15)], (0.1, 0.1, 0.1), (0.9, 0.9, 0.9), resolution=0.05))
    write("fuzz_planner", "2d-goal-in-collision", planner_seed(2, [((0.9, 0.5), 0.1)], (0.1, 0.5), (0.9, 0.5)))
    write("fuzz_planner", "2d-max-samples-0", planner_seed(2, [], (0.1, 0.5), (0.9, 0.5), max_samples_zero=True))


# --- fuzz_narrow_phase: [wild][shape a][shape b][move b next to a] ------------------------------
# A shape: [kind][sizes: 3 x u16 unit][quaternion: 4 x u16][position: 3 x u16]; random bytes are
# already good pairs, so a few generic inputs and one of each kind pair next to each other.
def make_narrow_phase():
    generic("fuzz_narrow_phase", 18)
    rng = random.Random(1800)
    for ka in range(4):
        for kb in range(ka, 4):
            body = bytes(rng.randrange(256) for _ in range(40))
            write("fuzz_narrow_phase", "pair-%d-%d" % (ka, kb),
                  bytes([0, ka]) + body[:20] + bytes([kb]) + body[20:] + bytes([1]))


if __name__ == "__main__":
    make_pca()
    make_neighbors()
    make_regions()
    make_planner()
    make_narrow_phase()
