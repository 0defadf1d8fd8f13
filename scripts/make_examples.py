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


def main():
    out = os.path.join(os.path.dirname(__file__), "..", "examples")
    luminous_ceiling_room(os.path.join(out, "luminous-ceiling-room.gltf"))


if __name__ == "__main__":
    main()
