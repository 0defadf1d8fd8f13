#!/usr/bin/env python3
"""Writes the example scenes in examples/ (run from the repository root). The scenes are
generated, not drawn, so their geometry is exact and documented here."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_writer import Gltf, rect, box_outside, wall_with_holes  # noqa: E402


def luminous_ceiling_room(path):
    """6 x 4 m room, 3 m high, lit by two 1.2 x 0.6 m luminous ceiling panels of 1500 cd/m2
    (about 3 400 lm each), with a desk. The radiosity textbook case: no daylight."""
    g = Gltf()
    W, D, H = 6.0, 4.0, 3.0
    floor = g.material("floor", (0.3, 0.3, 0.3))
    wall = g.material("wall", (0.7, 0.7, 0.7))
    ceiling = g.material("ceiling", (0.8, 0.8, 0.8))
    panel = g.material("panel", (0.8, 0.8, 0.8), luminance=1500.0)
    desk = g.material("desk", (0.5, 0.35, 0.2))
    g.mesh("floor", rect((0, 0, 0), (0, 0, D), (W, 0, 0)), floor)
    g.mesh("ceiling", rect((0, H, 0), (W, 0, 0), (0, 0, D)), ceiling)
    g.mesh("wall west", rect((0, 0, 0), (0, H, 0), (0, 0, D)), wall)
    g.mesh("wall east", rect((W, 0, 0), (0, 0, D), (0, H, 0)), wall)
    g.mesh("wall north", rect((0, 0, 0), (W, 0, 0), (0, H, 0)), wall)
    g.mesh("wall south", rect((0, 0, D), (0, H, 0), (W, 0, 0)), wall)
    for x0 in (1.4, 3.4):
        # Hung 2 cm below the ceiling, facing down.
        g.mesh("panel %.1f" % x0, rect((x0, H - 0.02, 1.7), (1.2, 0, 0), (0, 0, 0.6)), panel)
    g.mesh("desk", box_outside((2.2, 0.0, 1.4), (3.8, 0.74, 2.2)), desk)
    g.camera("view from the door", (5.5, 1.6, 3.6), (1.0, 1.0, 0.5))
    g.write(path)


def office(path):
    """A furnished 12 x 8 m open-plan office, 3 m high, in a building with 0.3 m thick walls.
    Windows on the south facade (+z) under a 1 m overhang and on the east facade (+x); a 12 m
    high neighbouring block stands 8 m east of it; an 80 x 80 m ground. -Z is north."""
    import math
    g = Gltf()
    W, D, H, T = 12.0, 8.0, 3.0, 0.3
    floor = g.material("carpet", (0.2, 0.2, 0.2))
    wall = g.material("wall paint", (0.7, 0.7, 0.68))
    ceiling = g.material("ceiling tile", (0.82, 0.82, 0.82))
    reveal = g.material("reveal", (0.6, 0.6, 0.6))
    desk = g.material("desk laminate", (0.55, 0.45, 0.35))
    screen = g.material("partition fabric", (0.35, 0.4, 0.5))
    cabinet = g.material("cabinet", (0.6, 0.6, 0.6))
    glass = g.material("clear double glazing", (1, 1, 1), transmission=0.78, ior=1.52)
    facade = g.material("facade render", (0.45, 0.43, 0.4), role="exterior")
    roof = g.material("roof", (0.15, 0.15, 0.15), role="exterior")
    ground = g.material("ground", (0.2, 0.2, 0.2), role="exterior")
    brick = g.material("neighbour brick", (0.35, 0.25, 0.2), role="exterior")

    # Interior shell: fronts face the room.
    south_windows = [(0.8 + i * 2.9, 0.9, 0.8 + i * 2.9 + 2.0, 2.4) for i in range(4)]   # (x0, y0, x1, y1)
    east_windows = [(1.5 + i * 3.0, 0.9, 1.5 + i * 3.0 + 1.6, 2.4) for i in range(2)]    # (z0, y0, z1, y1)
    g.mesh("floor", rect((0, 0, 0), (0, 0, D), (W, 0, 0)), floor)
    g.mesh("ceiling", rect((0, H, 0), (W, 0, 0), (0, 0, D)), ceiling)
    g.mesh("wall west", rect((0, 0, 0), (0, H, 0), (0, 0, D)), wall)
    g.mesh("wall north", rect((0, 0, 0), (W, 0, 0), (0, H, 0)), wall)
    # South wall z = D faces -z: u = y, v = x. Holes in (u, v) = (y, x).
    g.mesh("wall south", wall_with_holes((0, 0, D), H, W, (0, 1, 0), (1, 0, 0),
                                         [(y0, x0, y1, x1) for (x0, y0, x1, y1) in south_windows]), wall)
    # East wall x = W faces -x: u = z, v = y.
    g.mesh("wall east", wall_with_holes((W, 0, 0), D, H, (0, 0, 1), (0, 1, 0),
                                        [(z0, y0, z1, y1) for (z0, y0, z1, y1) in east_windows]), wall)
    # Glazing in the outer plane of the wall, reveals between the inner and outer planes.
    for i, (x0, y0, x1, y1) in enumerate(south_windows):
        z = D + T
        g.mesh("south window %d" % (i + 1), rect((x0, y0, z), (0, y1 - y0, 0), (x1 - x0, 0, 0)), glass)
        g.mesh("south reveal %d" % (i + 1),
               rect((x0, y0, D), (0, 0, T), (x1 - x0, 0, 0)) +       # sill, faces +y
               rect((x0, y1, D), (x1 - x0, 0, 0), (0, 0, T)) +       # head, faces -y
               rect((x0, y0, D), (0, y1 - y0, 0), (0, 0, T)) +       # jamb x0, faces +x
               rect((x1, y0, D), (0, 0, T), (0, y1 - y0, 0)), reveal)  # jamb x1, faces -x
    for i, (z0, y0, z1, y1) in enumerate(east_windows):
        x = W + T
        g.mesh("east window %d" % (i + 1), rect((x, y0, z0), (0, 0, z1 - z0), (0, y1 - y0, 0)), glass)
        g.mesh("east reveal %d" % (i + 1),
               rect((W, y0, z0), (0, 0, z1 - z0), (T, 0, 0)) +       # sill, faces +y
               rect((W, y1, z0), (T, 0, 0), (0, 0, z1 - z0)) +       # head, faces -y
               rect((W, y0, z0), (T, 0, 0), (0, y1 - y0, 0)) +       # jamb z0, faces +z
               rect((W, y0, z1), (0, y1 - y0, 0), (T, 0, 0)), reveal)  # jamb z1, faces -z

    # Furniture: two rows of desks with low partitions, low cabinets (under the 0.85 m work plane)
    # along the north wall.
    for row, z0 in enumerate((2.2, 5.2)):
        for k in range(4):
            x0 = 1.2 + k * 2.6
            g.mesh("desk %d-%d" % (row + 1, k + 1), box_outside((x0, 0.72, z0), (x0 + 1.8, 0.75, z0 + 0.8)), desk)
            g.mesh("desk legs %d-%d" % (row + 1, k + 1),
                   box_outside((x0 + 0.05, 0, z0 + 0.05), (x0 + 0.1, 0.72, z0 + 0.75)) +
                   box_outside((x0 + 1.7, 0, z0 + 0.05), (x0 + 1.75, 0.72, z0 + 0.75)), desk)
        g.mesh("partition %d" % (row + 1), box_outside((1.2, 0, z0 + 0.8), (11.0, 1.2, z0 + 0.84)), screen)
    g.mesh("cabinets", box_outside((0.5, 0, 0.0), (5.0, 0.8, 0.5)), cabinet)

    # The building from outside: outer faces of the walls with the window holes, and the roof.
    Wo, Do, Ho = W + T, D + T, H + 0.3
    g.mesh("facade south", wall_with_holes((-T, 0, Do), Wo + T, Ho, (1, 0, 0), (0, 1, 0),
                                           [(x0 + T, y0, x1 + T, y1) for (x0, y0, x1, y1) in south_windows]),
           facade)
    g.mesh("facade east", wall_with_holes((Wo, 0, -T), Ho, Do + T, (0, 1, 0), (0, 0, 1),
                                          [(y0, z0 + T, y1, z1 + T) for (z0, y0, z1, y1) in east_windows]),
           facade)
    g.mesh("facade north", rect((-T, 0, -T), (0, Ho, 0), (Wo + T, 0, 0)), facade)
    g.mesh("facade west", rect((-T, 0, -T), (0, 0, Do + T), (0, Ho, 0)), facade)
    g.mesh("roof", rect((-T, Ho, -T), (0, 0, Do + T), (Wo + T, 0, 0)), roof)
    g.mesh("overhang", box_outside((-T, 2.75, Do), (Wo, 2.9, Do + 1.0)), facade)
    g.mesh("neighbour", box_outside((Wo + 8, 0, -6), (Wo + 18, 12, 14)), brick)
    g.mesh("ground", rect((-40, -0.01, -40), (0, 0, 80), (80, 0, 0)), ground)
    g.camera("view towards the south windows", (1.0, 1.6, 0.8), (7.0, 1.2, 8.0))
    g.camera("view towards the east windows", (2.0, 1.6, 6.5), (12.0, 1.3, 3.0))
    g.write(path)


def skylit_hall(path):
    """An 8 x 12 m hall, 4 m high, lit only by a glazed barrel vault along its ridge: a
    half-cylinder of 1.5 m radius over a 3 m wide slot in the ceiling, faceted into 16 strips,
    with glazed half-disc ends. Non-planar glazing: every facet transfers on its own."""
    import math
    g = Gltf()
    W, D, H, R = 8.0, 12.0, 4.0, 1.5
    floor = g.material("floor", (0.35, 0.33, 0.3))
    wall = g.material("wall", (0.75, 0.75, 0.75))
    glass = g.material("vault glazing", (1, 1, 1), transmission=0.8, ior=1.52)
    frame = g.material("roof", (0.3, 0.3, 0.3), role="exterior")
    g.mesh("floor", rect((0, 0, 0), (0, 0, D), (W, 0, 0)), floor)
    g.mesh("wall west", rect((0, 0, 0), (0, H, 0), (0, 0, D)), wall)
    g.mesh("wall east", rect((W, 0, 0), (0, 0, D), (0, H, 0)), wall)
    g.mesh("wall north", rect((0, 0, 0), (W, 0, 0), (0, H, 0)), wall)
    g.mesh("wall south", rect((0, 0, D), (0, H, 0), (W, 0, 0)), wall)
    # Ceiling (faces -y) with the slot x in [W/2 - R, W/2 + R] along the whole length.
    cx = W / 2
    g.mesh("ceiling", rect((0, H, 0), (cx - R, 0, 0), (0, 0, D)) +
           rect((cx + R, H, 0), (W - cx - R, 0, 0), (0, 0, D)), wall)
    n = 16
    tris = []
    for k in range(n):
        a0, a1 = math.pi * k / n, math.pi * (k + 1) / n
        p0 = (cx + R * math.cos(a0), H + R * math.sin(a0))
        p1 = (cx + R * math.cos(a1), H + R * math.sin(a1))
        # Facet between angles a0 and a1 along z; its front faces the axis (the inside).
        a = (p0[0], p0[1], 0.0)
        b = (p1[0], p1[1], 0.0)
        tris += rect(a, (0, 0, D), (b[0] - a[0], b[1] - a[1], 0))
    g.mesh("barrel vault", tris, glass)
    ends = []
    for k in range(n):
        a0, a1 = math.pi * k / n, math.pi * (k + 1) / n
        q0 = (cx + R * math.cos(a0), H + R * math.sin(a0))
        q1 = (cx + R * math.cos(a1), H + R * math.sin(a1))
        ends.append(((cx, H, 0.0), (q0[0], q0[1], 0.0), (q1[0], q1[1], 0.0)))   # north end faces +z
        ends.append(((cx, H, D), (q1[0], q1[1], D), (q0[0], q0[1], D)))         # south end faces -z
    g.mesh("vault ends", ends, glass)
    g.mesh("roof", rect((-0.3, H + 0.01, -0.3), (0, 0, D + 0.6), (cx - R + 0.3, 0, 0)) +
           rect((cx + R, H + 0.01, -0.3), (0, 0, D + 0.6), (W - cx - R + 0.3, 0, 0)), frame)
    g.camera("looking along the hall", (4.0, 1.6, 0.6), (4.0, 2.5, 11.0))
    g.write(path)


def main():
    out = os.path.join(os.path.dirname(__file__), "..", "examples")
    luminous_ceiling_room(os.path.join(out, "luminous-ceiling-room.gltf"))
    office(os.path.join(out, "office.gltf"))
    skylit_hall(os.path.join(out, "skylit-hall.gltf"))


if __name__ == "__main__":
    main()
