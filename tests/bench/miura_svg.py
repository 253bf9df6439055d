#!/usr/bin/env python3
"""An n × n Miura-ori crease pattern in Origami Simulator's SVG convention (black border, red
mountains, blue valleys, stroke opacity × 180° the fold angle), for timing large crease patterns
from file to fold: 2n(n-1) creases, so n = 50 gives 4,900, as many as Origami Simulator's largest
examples.

Usage: tests/bench/miura_svg.py N OUT.svg
Then:  time build/src/paperfold convert OUT.svg OUT.json && time build/src/paperfold fold OUT.json --fold-amount 0.5 --report -

The parallelograms have sides 1 (20° off the x axis) and 1 (along y); the angles are those of its
rigid state with the straight creases at 62.6° and the zigzags at 121.3° (assets/miura-ori.json)."""
import math
import sys

n, out = int(sys.argv[1]), sys.argv[2]
scale = 100.0
dx, dy = math.cos(math.radians(20)), math.sin(math.radians(20))
zigzag_angle, straight_angle = 121.319062507, 62.6


def point(i, j):
    return (i * dx * scale, (j + (dy if i % 2 else 0.0)) * scale)


def line(p, q, colour, angle):
    return (f'<line fill="none" stroke="{colour}" opacity="{angle / 180:.9f}" '
            f'x1="{p[0]:.6f}" y1="{p[1]:.6f}" x2="{q[0]:.6f}" y2="{q[1]:.6f}"/>')


shapes = []
border = [point(i, 0) for i in range(n + 1)] + [point(i, n) for i in range(n, -1, -1)]
shapes.append('<polygon fill="none" stroke="#000000" points="' +
              " ".join(f"{x:.6f},{y:.6f}" for x, y in border) + '"/>')
for j in range(1, n):  # zigzags: mountains on odd rows, valleys on even ones
    for i in range(n):
        shapes.append(line(point(i, j), point(i + 1, j), "#FF0000" if j % 2 else "#0000FF", zigzag_angle))
for i in range(1, n):  # straight creases: alternating along each line
    for j in range(n):
        shapes.append(line(point(i, j), point(i, j + 1), "#0000FF" if (i + j) % 2 else "#FF0000", straight_angle))
w, h = n * dx * scale, (n + dy) * scale
with open(out, "w") as f:
    f.write(f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="-10 -10 {w + 20:.3f} {h + 20:.3f}">\n')
    f.write("\n".join(shapes) + "\n</svg>\n")
