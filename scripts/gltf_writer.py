"""A small glTF 2.0 writer for the example scenes: rectangles and boxes with materials, dayflux
roles (extras.dayflux.role) and the KHR material extensions dayflux reads. Output is a .gltf
with its buffer embedded as a base64 data URI, so each example is one self-contained file."""
import base64
import json
import struct


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


class Gltf:
    def __init__(self):
        self.materials = []
        self.material_index = {}
        self.meshes = []
        self.nodes = []
        self.cameras = []
        self.data = bytearray()
        self.accessors = []
        self.views = []

    def material(self, name, colour=(0.5, 0.5, 0.5), luminance=None, transmission=None, ior=None,
                 double_sided=False, role=None):
        if name in self.material_index:
            return self.material_index[name]
        m = {"name": name,
             "pbrMetallicRoughness": {"baseColorFactor": [colour[0], colour[1], colour[2], 1.0],
                                      "metallicFactor": 0.0, "roughnessFactor": 1.0}}
        ext = {}
        if luminance is not None:
            m["emissiveFactor"] = [1.0, 1.0, 1.0]
            ext["KHR_materials_emissive_strength"] = {"emissiveStrength": luminance}
        if transmission is not None:
            ext["KHR_materials_transmission"] = {"transmissionFactor": transmission}
        if ior is not None:
            ext["KHR_materials_ior"] = {"ior": ior}
        if ext:
            m["extensions"] = ext
        if double_sided:
            m["doubleSided"] = True
        if role:
            m["extras"] = {"dayflux": {"role": role}}
        self.materials.append(m)
        self.material_index[name] = len(self.materials) - 1
        return len(self.materials) - 1

    def _accessor(self, payload, count, kind, component, target, minmax=None):
        while len(self.data) % 4:
            self.data.append(0)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload),
                           "target": target})
        self.data.extend(payload)
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count,
               "type": kind}
        if minmax:
            acc["min"], acc["max"] = minmax
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def mesh(self, name, triangles, material, role=None, node_role=None):
        """triangles: list of (p0, p1, p2), counter-clockwise seen from the front."""
        positions = [p for t in triangles for p in t]
        lo = [min(p[i] for p in positions) for i in range(3)]
        hi = [max(p[i] for p in positions) for i in range(3)]
        pos = self._accessor(b"".join(struct.pack("<3f", *p) for p in positions), len(positions),
                             "VEC3", 5126, 34962, (lo, hi))
        idx = self._accessor(b"".join(struct.pack("<I", i) for i in range(len(positions))),
                             len(positions), "SCALAR", 5125, 34963)
        mesh = {"name": name, "primitives": [{"attributes": {"POSITION": pos}, "indices": idx,
                                              "material": material}]}
        if role:
            mesh["extras"] = {"dayflux": {"role": role}}
        self.meshes.append(mesh)
        node = {"name": name, "mesh": len(self.meshes) - 1}
        if node_role:
            node["extras"] = {"dayflux": {"role": node_role}}
        self.nodes.append(node)

    def camera(self, name, position, target, yfov_deg=60.0, aspect=1.5):
        import math
        d = sub(target, position)
        length = math.sqrt(sum(x * x for x in d))
        d = scale(d, 1 / length)
        # Node rotation taking -Z to d with +Y kept up (yaw then pitch), as a quaternion.
        yaw = math.atan2(-d[0], -d[2])
        pitch = math.asin(max(-1.0, min(1.0, d[1])))
        cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
        cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
        q = (cy * sp, sy * cp, -sy * sp, cy * cp)  # (x, y, z, w) of yaw(Y) * pitch(X)
        self.cameras.append({"type": "perspective", "name": name,
                             "perspective": {"yfov": math.radians(yfov_deg), "aspectRatio": aspect,
                                             "znear": 0.05}})
        self.nodes.append({"name": name, "camera": len(self.cameras) - 1,
                           "translation": list(position), "rotation": list(q)})

    def write(self, path, generator="dayflux scripts/gltf_writer.py"):
        doc = {"asset": {"version": "2.0", "generator": generator},
               "scene": 0, "scenes": [{"nodes": list(range(len(self.nodes)))}],
               "nodes": self.nodes, "meshes": self.meshes, "materials": self.materials,
               "accessors": self.accessors, "bufferViews": self.views,
               "buffers": [{"byteLength": len(self.data),
                            "uri": "data:application/octet-stream;base64," +
                                   base64.b64encode(bytes(self.data)).decode()}]}
        if self.cameras:
            doc["cameras"] = self.cameras
        used = set()
        for m in self.materials:
            used.update(m.get("extensions", {}).keys())
        if used:
            doc["extensionsUsed"] = sorted(used)
        with open(path, "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")


def rect(origin, u, v):
    """Rectangle origin, origin+u, origin+u+v, origin+v; its front faces u x v."""
    a, b, c, d = origin, add(origin, u), add(add(origin, u), v), add(origin, v)
    return [(a, b, c), (a, c, d)]


def box_outside(lo, hi):
    """Closed box with its faces' fronts outwards (furniture, buildings)."""
    dx, dy, dz = (hi[0] - lo[0], 0, 0), (0, hi[1] - lo[1], 0), (0, 0, hi[2] - lo[2])
    hx = (hi[0], lo[1], lo[2])
    hy = (lo[0], hi[1], lo[2])
    hz = (lo[0], lo[1], hi[2])
    return (rect(lo, dx, dz) +      # bottom, faces -y
            rect(hy, dz, dx) +      # top, faces +y
            rect(lo, dz, dy) +      # x-, faces -x
            rect(hx, dy, dz) +      # x+, faces +x
            rect(lo, dy, dx) +      # z-, faces -z
            rect(hz, dx, dy))       # z+, faces +z


def wall_with_holes(origin, u_len, v_len, u_dir, v_dir, holes):
    """A rectangular wall (front u x v) with rectangular holes [(u0, v0, u1, v1)], split into
    rectangles around them: returns triangles."""
    us = sorted({0.0, u_len} | {h[0] for h in holes} | {h[2] for h in holes})
    vs = sorted({0.0, v_len} | {h[1] for h in holes} | {h[3] for h in holes})
    tris = []
    for i in range(len(us) - 1):
        for j in range(len(vs) - 1):
            cu, cv = 0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1])
            if any(h[0] <= cu <= h[2] and h[1] <= cv <= h[3] for h in holes):
                continue
            o = add(origin, add(scale(u_dir, us[i]), scale(v_dir, vs[j])))
            tris += rect(o, scale(u_dir, us[i + 1] - us[i]), scale(v_dir, vs[j + 1] - vs[j]))
    return tris
