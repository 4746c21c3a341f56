#!/usr/bin/env python3
"""Writes the map suite's PNGs (RGB, 8 bit; top row = +y edge). Legend:
black = lethal, white = free, grey v (64..254) = cost-weighted (darker = costlier),
red = start, green = goal, blue = unknown (optimistic). Run: ./make_maps.py (in this dir)."""
import struct
import zlib

W, B, R, G, U = (255, 255, 255), (0, 0, 0), (255, 0, 0), (0, 255, 0), (0, 0, 255)


def write_png(name, rows):
    h, w = len(rows), len(rows[0])
    raw = b''.join(b'\x00' + bytes(c for px in row for c in px) for row in rows)

    def chunk(t, data):
        return struct.pack('>I', len(data)) + t + data + struct.pack('>I', zlib.crc32(t + data) & 0xffffffff)
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    with open(name, 'wb') as f:
        f.write(png)


def grid(w, h, fill=W):
    return [[fill for _ in range(w)] for _ in range(h)]


# open: 60 x 40, nothing but a grey (costly) band the path should go around or through.
m = grid(60, 40)
for y in range(5, 35):
    for x in range(28, 32):
        m[y][x] = (120, 120, 120)
m[20][3], m[20][56] = R, G
write_png('open.png', m)

# maze: 41 x 41 corridors of width 1 (walls on even rows/columns, a fixed spanning tree).
import random
rnd = random.Random(5)
n = 20
m = grid(2 * n + 1, 2 * n + 1, B)
seen = [[False] * n for _ in range(n)]
stack = [(0, 0)]
seen[0][0] = True
m[1][1] = W
while stack:
    cx, cy = stack[-1]
    nbrs = [(cx + dx, cy + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= cx + dx < n and 0 <= cy + dy < n and not seen[cy + dy][cx + dx]]
    if not nbrs:
        stack.pop()
        continue
    nx, ny = rnd.choice(nbrs)
    seen[ny][nx] = True
    m[2 * ny + 1][2 * nx + 1] = W
    m[cy + ny + 1][cx + nx + 1] = W
    stack.append((nx, ny))
m[1][1], m[2 * n - 1][2 * n - 1] = R, G
write_png('maze.png', m)

# no_path: the goal inside a closed ring whose walls are only diagonally connected
# (no corner cutting), plus unknown cells outside.
m = grid(40, 40)
for i in range(10):
    for (x, y) in ((20 + i, 10 + i), (30 - i, 20 + i), (20 - i, 30 - i), (10 + i, 20 - i)):
        m[y][x] = B
for y in range(0, 40, 3):
    m[y][2] = U
m[20][20], m[2][35] = G, R
write_png('no_path.png', m)

# narrow_gap: a wall across the map with one single-cell gap far from the straight line.
m = grid(50, 30)
for y in range(30):
    m[y][25] = B
m[3][25] = W
m[15][5], m[15][45] = R, G
write_png('narrow_gap.png', m)
