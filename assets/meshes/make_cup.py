#!/usr/bin/env python3
"""Writes cup.obj: the cup of assets/scenes/tower12.yaml, an open cylindrical shell with a bottom.

Metres, centred on the cup's centre (z from -0.05 to 0.05), axis along z: outer radius 0.04,
wall 4 mm, bottom 6 mm, 32 segments; a closed surface (outer wall, rim, inner wall, inner floor,
outer bottom) with counter-clockwise faces seen from outside. Run: python3 make_cup.py > cup.obj
"""
import math

N, R, WALL, FLOOR, H = 32, 0.04, 0.004, 0.006, 0.1
z0, z1, zf = -H / 2, H / 2, -H / 2 + FLOOR
rings = [(R, z0), (R, z1), (R - WALL, z1), (R - WALL, zf)]  # outer bottom/top, inner top/floor

print("# cup.obj: written by make_cup.py (LGP Workbench); metres, centred, z up")
print("o cup")
for r, z in rings:
    for k in range(N):
        a = 2 * math.pi * k / N
        print(f"v {r * math.cos(a):.6f} {r * math.sin(a):.6f} {z:.6f}")
print(f"v 0 0 {z0:.6f}")  # centre of the outer bottom
print(f"v 0 0 {zf:.6f}")  # centre of the inner floor
bottom, floor = 4 * N + 1, 4 * N + 2


def v(ring, k):  # 1-based OBJ index
    return ring * N + k % N + 1


for k in range(N):
    # Walls and rim: quads between consecutive rings, split into two triangles.
    for ring in range(3):
        a, b, c, d = v(ring, k), v(ring, k + 1), v(ring + 1, k + 1), v(ring + 1, k)
        print(f"f {a} {b} {c}")
        print(f"f {a} {c} {d}")
    print(f"f {floor} {v(3, k)} {v(3, k + 1)}")  # inner floor, facing up
    print(f"f {bottom} {v(0, k + 1)} {v(0, k)}")  # outer bottom, facing down
