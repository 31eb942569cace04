#!/usr/bin/env python3
"""Writes the generated glTF seeds in this folder (run it after changing it; the files are committed).

Small valid models that together use every material, texture and sampler feature glTF has, so the
fuzzer starts from inputs that reach every branch of the loader and the view bridge:

  materials.gltf           every PBR texture slot (base colour, metallic-roughness, normal with
                           scale, occlusion with strength, emissive), texCoord 0 and 1,
                           KHR_texture_transform, samplers with every wrap and filter mode, a
                           sampler-less texture, alpha modes OPAQUE / MASK / BLEND, double-sided,
                           COLOR_0, several primitives per mesh and every primitive mode
  morph_skin_anim.gltf     morph targets with a weights channel, a two-joint skin, and
                           translation / rotation / scale channels with STEP, LINEAR and
                           CUBICSPLINE interpolation
  image_in_buffer.glb      a GLB whose texture image lives in a bufferView
  texcoord1.gltf           regression (issue 9): a base colour texture read through TEXCOORD_1
  texture_no_source.gltf   regression: a texture without a `source` image
  texture_unresolved_sampler.gltf  regression: a texture whose sampler index does not resolve

The three regression files are also the bridge tests' fixtures (tests/model/model_upload_test.cpp):
a green base colour factor (0.2, 0.8, 0.2) and a pure red 2x2 texture, on a quad facing +z.
"""

import base64
import json
import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent / "seeds"


def png(width, height, rgba):
    rows = b"".join(b"\x00" + bytes(rgba[y * width * 4:(y + 1) * width * 4]) for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


RED = png(2, 2, [255, 0, 0, 255] * 4)
CHECKER = png(2, 2, [255, 255, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 128])


def data_uri(mime, data):
    return "data:" + mime + ";base64," + base64.b64encode(data).decode()


class Buffer:
    """One buffer of accessors; `doc()` wraps them around the other top-level members."""

    def __init__(self):
        self.data = b""
        self.views = []
        self.accessors = []

    def add(self, fmt, values, component_type, kind, minmax=False):
        while len(self.data) % 4:
            self.data += b"\0"
        raw = struct.pack("<" + fmt * len(values), *values)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)})
        self.data += raw
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[kind]
        accessor = {"bufferView": len(self.views) - 1, "componentType": component_type,
                    "count": len(values) // width, "type": kind}
        if minmax:
            columns = [values[i::width] for i in range(width)]
            accessor["min"] = [min(c) for c in columns]
            accessor["max"] = [max(c) for c in columns]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def floats(self, values, kind, minmax=False):
        return self.add("f", values, 5126, kind, minmax)

    def doc(self, **members):
        doc = {"asset": {"version": "2.0", "generator": "tests/assets/fuzz/make_seeds.py"}}
        doc["buffers"] = [{"byteLength": len(self.data),
                           "uri": data_uri("application/octet-stream", self.data)}]
        doc["bufferViews"] = self.views
        doc["accessors"] = self.accessors
        doc.update(members)
        return doc


QUAD_POSITIONS = [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]
QUAD_UVS = [0, 1, 1, 1, 1, 0, 0, 0]
QUAD_INDICES = [0, 1, 2, 0, 2, 3]


def quad(buffer, uv_sets=1):
    attributes = {"POSITION": buffer.floats(QUAD_POSITIONS, "VEC3", minmax=True),
                  "NORMAL": buffer.floats([0, 0, 1] * 4, "VEC3")}
    for s in range(uv_sets):
        attributes["TEXCOORD_%d" % s] = buffer.floats(QUAD_UVS, "VEC2")
    return attributes, buffer.add("H", QUAD_INDICES, 5123, "SCALAR")


def regression(texture, texcoord=0, samplers=None):
    buffer = Buffer()
    attributes, indices = quad(buffer, uv_sets=2)
    members = {
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "images": [{"uri": data_uri("image/png", RED)}],
        "textures": [texture],
        "materials": [{"pbrMetallicRoughness": {
            "baseColorFactor": [0.2, 0.8, 0.2, 1.0],
            "baseColorTexture": {"index": 0, "texCoord": texcoord}}}],
        "meshes": [{"primitives": [{"attributes": attributes, "indices": indices,
                                    "material": 0}]}],
    }
    if samplers is not None:
        members["samplers"] = samplers
    return buffer.doc(**members)


def materials():
    buffer = Buffer()
    attributes, indices = quad(buffer, uv_sets=2)
    attributes["TANGENT"] = buffer.floats([1, 0, 0, 1] * 4, "VEC4")
    attributes["COLOR_0"] = buffer.add("B", [255, 128, 0, 255] * 4, 5121, "VEC4")
    buffer.accessors[-1]["normalized"] = True
    wraps = [33071, 33648, 10497]  # CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT
    mins = [9728, 9729, 9984, 9985, 9986, 9987]  # NEAREST ... LINEAR_MIPMAP_LINEAR
    samplers = []
    for i, min_filter in enumerate(mins):
        samplers.append({"magFilter": [9728, 9729][i % 2], "minFilter": min_filter,
                         "wrapS": wraps[i % 3], "wrapT": wraps[(i + 1) % 3]})
    samplers.append({})  # every field defaulted
    textures = [{"source": i % 2, "sampler": i} for i in range(len(samplers))]
    textures.append({"source": 0})  # no sampler: repeat, auto filtering
    transform = {"KHR_texture_transform": {"offset": [0.5, 0], "rotation": 0.3,
                                           "scale": [2, 2], "texCoord": 1}}
    pbr_full = {
        "pbrMetallicRoughness": {
            "baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0.5, "roughnessFactor": 0.25,
            "baseColorTexture": {"index": 0, "texCoord": 0},
            "metallicRoughnessTexture": {"index": 1, "texCoord": 1}},
        "normalTexture": {"index": 2, "scale": 0.5},
        "occlusionTexture": {"index": 3, "strength": 0.75, "texCoord": 1},
        "emissiveTexture": {"index": 4},
        "emissiveFactor": [0.1, 0.2, 0.3],
        "alphaMode": "OPAQUE",
    }
    materials_list = [
        pbr_full,
        {"pbrMetallicRoughness": {"baseColorTexture": {"index": 5, "extensions": transform}},
         "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True},
        {"pbrMetallicRoughness": {"baseColorTexture": {"index": 6, "texCoord": 1},
                                  "baseColorFactor": [1, 1, 1, 0.5]},
         "alphaMode": "BLEND"},
        {"pbrMetallicRoughness": {"baseColorTexture": {"index": 7}}, "alphaMode": "MASK"},
        {"name": "factors only", "doubleSided": True},
    ]
    # One primitive per material, one without, and one per non-triangle mode.
    primitives = [{"attributes": attributes, "indices": indices, "material": m}
                  for m in range(len(materials_list))]
    primitives.append({"attributes": attributes, "indices": indices})
    for mode in [0, 1, 2, 3, 5, 6]:
        primitives.append({"attributes": attributes, "mode": mode, "material": 4})
    return buffer.doc(
        extensionsUsed=["KHR_texture_transform"],
        scene=0, scenes=[{"nodes": [0, 1]}],
        nodes=[{"mesh": 0}, {"mesh": 0, "translation": [3, 0, 0], "scale": [1, -1, 1]}],
        images=[{"uri": data_uri("image/png", RED)}, {"uri": data_uri("image/png", CHECKER)}],
        samplers=samplers, textures=textures, materials=materials_list,
        meshes=[{"name": "every material", "primitives": primitives}])


def morph_skin_anim():
    buffer = Buffer()
    positions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0, 1, 2, 0]
    attributes = {"POSITION": buffer.floats(positions, "VEC3", minmax=True),
                  "JOINTS_0": buffer.add("B", [0, 1, 0, 0] * 6, 5121, "VEC4"),
                  "WEIGHTS_0": buffer.floats([1, 0, 0, 0] * 2 + [0.5, 0.5, 0, 0] * 2 +
                                             [0, 1, 0, 0] * 2, "VEC4")}
    indices = buffer.add("H", [0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4], 5123, "SCALAR")
    target = {"POSITION": buffer.floats([0, 0, 0.5] * 6, "VEC3", minmax=True)}
    ibm = buffer.floats([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1], "MAT4")
    times = buffer.floats([0, 0.5, 1], "SCALAR", minmax=True)
    step = buffer.floats([0, 0, 0, 0, 0.2, 0, 0, 0, 0], "VEC3")
    linear = buffer.floats([0, 0, 0, 1, 0, 0, 0.383, 0.924, 0, 0, 0.707, 0.707], "VEC4")
    # CUBICSPLINE: in-tangent, value, out-tangent per key.
    cubic = buffer.floats([0, 0, 0, 1, 1, 1, 0, 0, 0,
                           0, 0, 0, 1.5, 1, 1, 0, 0, 0,
                           0, 0, 0, 1, 1, 1, 0, 0, 0], "VEC3")
    weights = buffer.floats([0, 1, 0], "SCALAR")
    cubic_rotation = buffer.floats([0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,
                                    0, 0, 0, 0, 0, 0.383, 0, 0.924, 0, 0, 0, 0,
                                    0, 0, 0, 0, 0, 0.707, 0, 0.707, 0, 0, 0, 0], "VEC4")
    return buffer.doc(
        scene=0, scenes=[{"nodes": [0, 1]}],
        nodes=[{"name": "skinned", "mesh": 0, "skin": 0},
               {"name": "root", "children": [2]},
               {"name": "tip", "translation": [0, 1, 0]}],
        skins=[{"joints": [1, 2], "inverseBindMatrices": ibm, "skeleton": 1}],
        meshes=[{"primitives": [{"attributes": attributes, "indices": indices,
                                 "targets": [target]}], "weights": [0]}],
        animations=[{"name": "every interpolation", "samplers": [
            {"input": times, "output": step, "interpolation": "STEP"},
            {"input": times, "output": linear, "interpolation": "LINEAR"},
            {"input": times, "output": cubic, "interpolation": "CUBICSPLINE"},
            {"input": times, "output": weights},
            {"input": times, "output": cubic_rotation, "interpolation": "CUBICSPLINE"},
        ], "channels": [
            {"sampler": 0, "target": {"node": 1, "path": "translation"}},
            {"sampler": 1, "target": {"node": 2, "path": "rotation"}},
            {"sampler": 2, "target": {"node": 2, "path": "scale"}},
            {"sampler": 3, "target": {"node": 0, "path": "weights"}},
            {"sampler": 4, "target": {"node": 1, "path": "rotation"}},
        ]}])


def image_in_buffer():
    buffer = Buffer()
    attributes, indices = quad(buffer)
    while len(buffer.data) % 4:
        buffer.data += b"\0"
    buffer.views.append({"buffer": 0, "byteOffset": len(buffer.data), "byteLength": len(CHECKER)})
    buffer.data += CHECKER
    while len(buffer.data) % 4:
        buffer.data += b"\0"
    doc = buffer.doc(
        scene=0, scenes=[{"nodes": [0]}], nodes=[{"mesh": 0}],
        images=[{"bufferView": len(buffer.views) - 1, "mimeType": "image/png"}],
        textures=[{"source": 0}],
        materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        meshes=[{"primitives": [{"attributes": attributes, "indices": indices, "material": 0}]}])
    del doc["buffers"][0]["uri"]  # the GLB's BIN chunk
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    bin_chunk = buffer.data
    total = 12 + 8 + len(text) + 8 + len(bin_chunk)
    return (struct.pack("<III", 0x46546C67, 2, total) +
            struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk)


def main():
    gltf = {
        "materials.gltf": materials(),
        "morph_skin_anim.gltf": morph_skin_anim(),
        "texcoord1.gltf": regression({"source": 0}, texcoord=1),
        "texture_no_source.gltf": regression({}),
        "texture_unresolved_sampler.gltf": regression({"source": 0, "sampler": 5}, samplers=[{}]),
    }
    for name, doc in gltf.items():
        (HERE / name).write_text(json.dumps(doc, separators=(",", ":")) + "\n")
    (HERE / "image_in_buffer.glb").write_bytes(image_in_buffer())


if __name__ == "__main__":
    main()
