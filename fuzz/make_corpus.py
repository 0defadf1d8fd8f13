#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora (fuzz/corpus/{gltf,pts,options}): small valid inputs that
between them reach each feature the parsers read, and a few slightly broken ones. The files are
kept in the repository; rerun this only to change them (python3 fuzz/make_corpus.py).

glTF seeds are compact JSON (fewer bytes for the fuzzer to mutate); a few come from
tests/data/gltf and tests/data/scenes, the rest are built here. External files do not exist in
the fuzzer's directory, so seeds that refer to them reach the "not found" paths."""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(HERE, "corpus")


def put(kind, name, data):
    os.makedirs(os.path.join(OUT, kind), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(OUT, kind, name), "wb") as f:
        f.write(data)


def compact(doc):
    return json.dumps(doc, separators=(",", ":"))


def from_tests(path):
    with open(os.path.join(ROOT, "tests", "data", path)) as f:
        return json.load(f)


def data_uri(payload, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(payload).decode())


def f32(*v):
    return struct.pack("<%df" % len(v), *v)


# --- glTF -------------------------------------------------------------------------------------

QUAD_POS = f32(0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0)
QUAD_IDX = struct.pack("<6H", 0, 1, 2, 0, 2, 3)


def quad_doc(buffer_uri=True):
    """A unit quad, two indexed triangles, default material."""
    payload = QUAD_POS + QUAD_IDX
    buf = {"byteLength": len(payload)}
    if buffer_uri:
        buf["uri"] = data_uri(payload)
    return {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
        "buffers": [buf],
    }, payload


def glb(json_text, bin_payload=None, json_pad=b" ", extra_chunks=(), trailing=b""):
    j = json_text.encode()
    while len(j) % 4:
        j += json_pad
    chunks = struct.pack("<II", len(j), 0x4E4F534A) + j
    for ctype, cdata in extra_chunks:
        chunks += struct.pack("<II", len(cdata), ctype) + cdata
    if bin_payload is not None:
        b = bin_payload
        while len(b) % 4:
            b += b"\0"
        chunks += struct.pack("<II", len(b), 0x004E4942) + b
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks + trailing


def feature_room():
    """Roles on node, mesh and material; glazing, ior, emission; a camera; TRS and matrix nodes;
    strip and fan modes; UNSIGNED_BYTE indices; byteStride; a sparse accessor; a texture."""
    data = bytearray()
    views, accessors = [], []

    def view(payload, stride=None):
        while len(data) % 4:
            data.append(0)
        v = {"buffer": 0, "byteOffset": len(data), "byteLength": len(payload)}
        if stride:
            v["byteStride"] = stride
        data.extend(payload)
        views.append(v)
        return len(views) - 1

    def accessor(**a):
        accessors.append(a)
        return len(accessors) - 1

    # Floor: interleaved position + padding (byteStride 16), UNSIGNED_BYTE indices.
    floor = b"".join(f32(*p) + b"\0\0\0\0" for p in [(0, 0, 0), (0, 0, 4), (4, 0, 4), (4, 0, 0)])
    floor_pos = accessor(bufferView=view(floor, 16), componentType=5126, count=4, type="VEC3",
                         min=[0, 0, 0], max=[4, 0, 4])
    floor_idx = accessor(bufferView=view(bytes([0, 1, 2, 0, 2, 3])), componentType=5121, count=6,
                         type="SCALAR")
    # Window: a triangle strip.
    win = accessor(bufferView=view(f32(0, 1, 0, 0, 2, 0, 1, 1, 0, 1, 2, 0)), componentType=5126,
                   count=4, type="VEC3", min=[0, 1, 0], max=[1, 2, 0])
    # Ceiling panel: a fan, with one vertex replaced by a sparse accessor.
    fan = view(f32(0, 3, 0, 1, 3, 0, 1, 3, 1, 0, 3, 1))
    sparse_idx = view(struct.pack("<H", 2))
    sparse_val = view(f32(1.5, 3, 1.5))
    panel = accessor(bufferView=fan, componentType=5126, count=4, type="VEC3",
                     min=[0, 3, 0], max=[1.5, 3, 1.5],
                     sparse={"count": 1,
                             "indices": {"bufferView": sparse_idx, "componentType": 5123},
                             "values": {"bufferView": sparse_val}})
    uv = accessor(bufferView=view(f32(0, 0, 1, 0, 1, 1, 0, 1)), componentType=5126, count=4,
                  type="VEC2")
    with open(os.path.join(ROOT, "tests", "data", "gltf", "checker_2x2.png"), "rb") as f:
        png = f.read()
    doc = {
        "asset": {"version": "2.0", "generator": "fuzz/make_corpus.py"},
        "extensionsUsed": ["KHR_materials_transmission", "KHR_materials_ior",
                           "KHR_materials_emissive_strength", "KHR_texture_transform"],
        "scene": 0,
        "scenes": [{"nodes": [0, 3]}],
        "nodes": [
            {"name": "room", "translation": [1, 0, 0], "scale": [1, 1, 1], "children": [1, 2]},
            {"name": "floor", "mesh": 0,
             "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
            {"name": "opening", "mesh": 1, "rotation": [0, 0.7071068, 0, 0.7071068],
             "extras": {"dayflux": {"role": "opening"}}},
            {"name": "view", "camera": 0, "translation": [2, 1.5, 3]},
        ],
        "meshes": [
            {"name": "floor", "primitives": [
                {"attributes": {"POSITION": floor_pos, "TEXCOORD_0": uv}, "indices": floor_idx,
                 "material": 0}]},
            {"name": "glass", "extras": {"dayflux": {"role": "window"}}, "primitives": [
                {"attributes": {"POSITION": win}, "mode": 5, "material": 1},
                {"attributes": {"POSITION": panel}, "mode": 6, "material": 2}]},
        ],
        "materials": [
            {"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
                                                       "baseColorTexture": {"index": 0}}},
            {"name": "glass", "doubleSided": True,
             "pbrMetallicRoughness": {"baseColorFactor": [0.9, 1, 0.9, 1]},
             "extensions": {"KHR_materials_transmission": {"transmissionFactor": 0.8},
                            "KHR_materials_ior": {"ior": 1.52}}},
            {"name": "luminous", "emissiveFactor": [1, 1, 1],
             "extras": {"dayflux": {"role": "interior"}},
             "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 500}}},
        ],
        "textures": [{"source": 0}],
        "images": [{"uri": data_uri(png, "image/png")}],
        "cameras": [{"type": "perspective",
                     "perspective": {"yfov": 1.0, "aspectRatio": 1.5, "znear": 0.05}}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(data), "uri": data_uri(bytes(data))}],
    }
    return doc


def gltf_seeds():
    quad, payload = quad_doc()
    put("gltf", "quad.gltf", compact(quad))
    for name in ["unit_quad_trs.gltf", "external_bin_missing.gltf"]:
        put("gltf", name, compact(from_tests("gltf/" + name)))
    with open(os.path.join(ROOT, "tests", "data", "gltf", "malformed_json.gltf"), "rb") as f:
        put("gltf", "malformed_json.gltf", f.read())
    for name in ["lit-box.gltf", "exterior-only.gltf"]:
        put("gltf", name, compact(from_tests("scenes/" + name)))
    put("gltf", "feature-room.gltf", compact(feature_room()))

    # Slightly broken JSON glTFs.
    bad, _ = quad_doc()
    bad["accessors"][0]["count"] = 400
    put("gltf", "accessor-past-view.gltf", compact(bad))
    bad, _ = quad_doc()
    bad["nodes"] = [{"children": [1]}, {"mesh": 0, "children": [0]}]
    put("gltf", "node-cycle.gltf", compact(bad))
    bad, _ = quad_doc()
    bad["buffers"][0]["uri"] = bad["buffers"][0]["uri"][:-8]
    put("gltf", "short-data-uri.gltf", compact(bad))

    # GLB: canonical; with NUL-padded JSON, an unknown chunk and trailing bytes; truncated.
    quad_bin, payload = quad_doc(buffer_uri=False)
    canonical = glb(compact(quad_bin), payload)
    put("gltf", "quad.glb", canonical)
    put("gltf", "quad-odd-chunks.glb",
        glb(compact(quad_bin), payload, json_pad=b"\0", extra_chunks=[(0x54584554, b"note")],
            trailing=b"\0\0\0\0"))
    put("gltf", "truncated.glb", canonical[:60])
    put("gltf", "glb-json-only.glb", glb(compact(quad)))

    regression_seeds("gltf", (".gltf", ".glb"))


def regression_seeds(kind, endings):
    """What the regression tests keep (tests/data/regressions), so the fuzzer starts from it."""
    regressions = os.path.join(ROOT, "tests", "data", "regressions")
    for name in sorted(os.listdir(regressions)) if os.path.isdir(regressions) else []:
        if name.endswith(endings):
            with open(os.path.join(regressions, name), "rb") as f:
                put(kind, "regression-" + name, f.read())


# --- .pts -------------------------------------------------------------------------------------

def pts_seeds():
    put("pts", "grid.pts", "0 0.85 0 0 1 0\n1 0.85 0 0 1 0\n2 0.85 0 0 1 0\n")
    put("pts", "comments.pts",
        "# x y z dx dy dz\n\n  1.5e0  +0.85 -2\t0 0 1  # facing +z\r\n.5 1 1E-3 -1 0 0\n")
    put("pts", "no-final-newline.pts", "0 0 0 0.577 0.577 0.577")
    put("pts", "five-numbers.pts", "0 0 0 0 1\n")
    put("pts", "zero-direction.pts", "1 2 3 0 0 0\n")
    put("pts", "not-finite.pts", "0 0 0 0 1 0\nnan 0 0 0 1 0\n1e999 0 0 0 1 0\n")
    put("pts", "comment-only.pts", "# nothing here\n\n")
    regression_seeds("pts", (".pts",))


# --- command line -----------------------------------------------------------------------------

def options_seeds():
    def args(name, *a):
        put("options", name, "\n".join(a) + "\n")

    args("minimal", "solve", "room.gltf", "--out", "out")
    args("place-and-time", "solve", "room.gltf", "--sky", "cie-clear", "--lat", "51.5", "--lon",
         "-0.12", "--tz", "0", "--date", "2024-06-21", "--time", "12:30", "--north", "15",
         "--out", "out", "--quiet")
    args("perez", "solve", "scene.glb", "--sky", "perez", "--dni", "700", "--dhi", "120",
         "--dew-point", "10", "--ground-reflectance", "0.2", "--grid", "0.85:0.5", "--out", "o")
    args("sun-and-views", "solve", "a.gltf", "--sun-altitude", "35", "--sun-azimuth", "180",
         "--direct-normal-lux", "80000", "--diffuse-horizontal-lux", "15000",
         "--view", "1,1.5,2:0,0,-1:60", "--view", "0,1,0:1,-0.2,0:90", "--out", "views")
    args("accuracy", "solve", "a.gltf", "--element-size", "0.25", "--exterior-element-size", "2",
         "--window-element-size", "0.1", "--patch-size", "1", "--hemicube", "128",
         "--sensor-hemicube", "64", "--window-hemicube", "256", "--tolerance", "0.005",
         "--hybrid-cells", "64", "--no-hybrid", "--fresnel", "schlick", "--gl", "osmesa",
         "--sensors", "points.pts", "--out", "x")
    args("help", "--help")
    args("version", "--version")
    args("options-only", "--sky", "cie:12", "--out", "out", "room.gltf")
    args("bad-number", "solve", "room.gltf", "--lat", "51.5x", "--out", "out")
    args("bad-view", "solve", "room.gltf", "--view", "1,2:0,0,0:200", "--out", "out")
    args("given-twice", "solve", "room.gltf", "--hemicube", "64", "--hemicube", "9999999999")
    put("options", "nul-separated", b"solve\0room.gltf\0--date\x002024-13-45\0--out\0o")
    regression_seeds("options", (".args",))


if __name__ == "__main__":
    gltf_seeds()
    pts_seeds()
    options_seeds()
