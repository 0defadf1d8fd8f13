#!/usr/bin/env python3
"""Writes the small scenes the command-line tests use into tests/data/scenes/."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_writer import Gltf, rect  # noqa: E402

OUT = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "scenes")


def room(g, w, d, h, wall, holes_south=()):
    g.mesh("floor", rect((0, 0, 0), (0, 0, d), (w, 0, 0)), wall)
    g.mesh("ceiling", rect((0, h, 0), (w, 0, 0), (0, 0, d)), wall)
    g.mesh("wall west", rect((0, 0, 0), (0, h, 0), (0, 0, d)), wall)
    g.mesh("wall east", rect((w, 0, 0), (0, 0, d), (0, h, 0)), wall)
    g.mesh("wall north", rect((0, 0, 0), (w, 0, 0), (0, h, 0)), wall)
    g.mesh("wall south", rect((0, 0, d), (0, h, 0), (w, 0, 0)), wall)


def lit_box():
    """2 x 2 x 2 m grey room with a 0.5 x 0.5 m luminous panel on the ceiling: no window."""
    g = Gltf()
    room(g, 2, 2, 2, g.material("grey", (0.5, 0.5, 0.5)))
    panel = g.material("panel", (0.5, 0.5, 0.5), luminance=2000.0)
    g.mesh("panel", rect((0.75, 1.99, 0.75), (0.5, 0, 0), (0, 0, 0.5)), panel)
    g.write(os.path.join(OUT, "lit-box.gltf"))


def exterior_only():
    """A window and exterior walls but no interior surface."""
    g = Gltf()
    ext = g.material("brick", (0.3, 0.2, 0.2), role="exterior")
    glass = g.material("glass", (1, 1, 1), transmission=0.8)
    g.mesh("ground", rect((-5, 0, -5), (0, 0, 10), (10, 0, 0)), ext)
    g.mesh("window", rect((0, 1, 0), (1, 0, 0), (0, 1, 0)), glass)
    g.write(os.path.join(OUT, "exterior-only.gltf"))


def window_box_room(g):
    """The room of window-box.gltf into g; returns its grey material."""
    from gltf_writer import wall_with_holes
    grey = g.material("grey", (0.5, 0.5, 0.5))
    glass = g.material("glass", (1, 1, 1), transmission=0.8, ior=1.52)
    W, H, D = 3.0, 2.5, 4.0
    g.mesh("floor", rect((0, 0, 0), (0, 0, D), (W, 0, 0)), grey)
    g.mesh("ceiling", rect((0, H, 0), (W, 0, 0), (0, 0, D)), grey)
    g.mesh("wall west", rect((0, 0, 0), (0, H, 0), (0, 0, D)), grey)
    g.mesh("wall east", rect((W, 0, 0), (0, 0, D), (0, H, 0)), grey)
    g.mesh("wall north", rect((0, 0, 0), (W, 0, 0), (0, H, 0)), grey)
    g.mesh("wall south", wall_with_holes((0, 0, D), H, W, (0, 1, 0), (1, 0, 0), [(0.9, 0.75, 2.1, 2.25)]), grey)
    g.mesh("window", rect((0.75, 0.9, D), (0, 1.2, 0), (1.5, 0, 0)), glass)
    return grey


def window_box():
    """3 x 2.5 x 4 m grey room with a 1.5 x 1.2 m glazed window in its south wall (z = 4)."""
    g = Gltf()
    window_box_room(g)
    g.write(os.path.join(OUT, "window-box.gltf"))


def cabinet_room():
    """window-box.gltf with a cabinet (faces out) standing on the floor in its north-west corner,
    x and z 0.1..1.1 m, 1 m high: at --grid 0.8:0.5 the four grid points x, z in {0.25, 0.75}
    lie inside it and are flagged. It has no bottom, as furniture on a floor is often modelled
    (the floor closes it)."""
    g = Gltf()
    grey = window_box_room(g)
    c0, c1, ch = 0.1, 1.1, 1.0
    cabinet = (rect((c0, ch, c0), (0, 0, c1 - c0), (c1 - c0, 0, 0)) +   # top, faces +y
               rect((c0, 0, c0), (0, 0, c1 - c0), (0, ch, 0)) +         # x-, faces -x
               rect((c1, 0, c0), (0, ch, 0), (0, 0, c1 - c0)) +         # x+, faces +x
               rect((c0, 0, c0), (0, ch, 0), (c1 - c0, 0, 0)) +         # z-, faces -z
               rect((c0, 0, c1), (c1 - c0, 0, 0), (0, ch, 0)))          # z+, faces +z
    g.mesh("cabinet", cabinet, grey)
    g.write(os.path.join(OUT, "cabinet-room.gltf"))


def main():
    os.makedirs(OUT, exist_ok=True)
    lit_box()
    exterior_only()
    window_box()
    cabinet_room()


if __name__ == "__main__":
    main()
