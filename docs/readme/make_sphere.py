#!/usr/bin/env python3
# python3 docs/readme/make_sphere.py [OUT.gltf]: the sphere of the README's shading comparison.
# A UV sphere with smooth normals, few segments: where per-vertex and per-pixel lighting differ.
import struct, base64, json, math, sys
seg, rings = 12, 8
pos, nrm, idx = [], [], []
for r in range(rings + 1):
    th = math.pi * r / rings
    for s in range(seg + 1):
        ph = 2 * math.pi * s / seg
        n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
        pos.append(n); nrm.append(n)
for r in range(rings):
    for s in range(seg):
        a = r * (seg + 1) + s; b = a + seg + 1
        idx += [a, a + 1, b, a + 1, b + 1, b]
pb = b''.join(struct.pack('<3f', *p) for p in pos)
nb = b''.join(struct.pack('<3f', *n) for n in nrm)
ib = b''.join(struct.pack('<H', i) for i in idx)
while len(ib) % 4: ib += b'\0'
buf = pb + nb + ib
doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
       "nodes": [{"mesh": 0}],
       "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
       "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1], "metallicFactor": 0, "roughnessFactor": 0.3}}],
       "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
       "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pb)},
                       {"buffer": 0, "byteOffset": len(pb), "byteLength": len(nb)},
                       {"buffer": 0, "byteOffset": len(pb) + len(nb), "byteLength": len(idx) * 2}],
       "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3", "min": [-1, -1, -1], "max": [1, 1, 1]},
                     {"bufferView": 1, "componentType": 5126, "count": len(nrm), "type": "VEC3"},
                     {"bufferView": 2, "componentType": 5123, "count": len(idx), "type": "SCALAR"}]}
json.dump(doc, open(sys.argv[1] if len(sys.argv) > 1 else 'sphere.gltf', 'w'))
