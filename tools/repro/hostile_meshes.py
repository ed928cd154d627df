#!/usr/bin/env python3
"""Writes one hostile mesh file (and a scene naming it as a part) for the item-11 reproducers.

usage: hostile_meshes.py CASE DIR   (CASE: gltf_deep_nodes, 3mf_missing_model, 3mf_zip_bomb,
                                     gltf_fifo_buffer, obj_fifo_mtllib)
Prints the scene's path. Nothing big is written: the zip bomb is ~10 MB that inflate to 10 GiB.
"""
import json
import os
import struct
import sys
import zipfile
import zlib

CUBE_OBJ = """v 0 0 0
v 1 0 0
v 0 1 0
f 1 2 3
"""

RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
<Relationship Target="/3D/{target}" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"""

CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"""


def gltf_deep_nodes(dir_, depth=20000):
    """a glTF whose nodes form one chain `depth` deep, the last holding a triangle"""
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    nodes = [{"name": "n%d" % i, "children": [i + 1]} for i in range(depth - 1)]
    nodes.append({"name": "n%d" % (depth - 1), "mesh": 0})
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": len(positions)}],
        "buffers": [{"byteLength": len(positions),
                     "uri": "data:application/octet-stream;base64,"
                            + __import__("base64").b64encode(positions).decode()}],
    }
    path = os.path.join(dir_, "deep.gltf")
    with open(path, "w") as f:
        json.dump(doc, f)
    return "deep.gltf"


def threemf_missing_model(dir_):
    """a 3MF whose _rels/.rels names a model part the zip does not hold"""
    path = os.path.join(dir_, "missing.3mf")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        z.writestr("_rels/.rels", RELS.format(target="3dmodel.model"))
    return "missing.3mf"


def threemf_zip_bomb(dir_, gib=10):
    """a 3MF whose model entry inflates to `gib` GiB of zeros (the zip's header says so honestly)"""
    chunk = b"\0" * (1 << 20)
    # one MiB of zeros deflated and flushed: the same bytes again for every further MiB
    c = zlib.compressobj(9, zlib.DEFLATED, -15)
    block = c.compress(chunk) + c.flush(zlib.Z_FULL_FLUSH)
    tail = c.flush(zlib.Z_FINISH)
    count = gib * 1024
    crc = 0
    # crc of `count` MiB of zeros, one MiB at a time (a few seconds)
    for _ in range(count):
        crc = zlib.crc32(chunk, crc)
    size = count << 20
    name = b"3D/3dmodel.model"
    path = os.path.join(dir_, "bomb.3mf")
    entries = []
    with open(path, "wb") as f:
        def add(name_b, data_writer, csize, usize, crc_, method):
            offset = f.tell()
            extra = b""
            zip64 = usize >= 0xFFFFFFFF or csize >= 0xFFFFFFFF
            if zip64:
                extra = struct.pack("<HHQQ", 1, 16, usize, csize)
            f.write(struct.pack("<IHHHHHIIIHH", 0x04034B50, 45, 0, method, 0, 0, crc_,
                                0xFFFFFFFF if zip64 else csize, 0xFFFFFFFF if zip64 else usize,
                                len(name_b), len(extra)))
            f.write(name_b + extra)
            data_writer()
            entries.append((name_b, csize, usize, crc_, method, offset))

        for n, text in ((b"[Content_Types].xml", CONTENT_TYPES),
                        (b"_rels/.rels", RELS.format(target="3dmodel.model"))):
            data = text.encode()
            add(n, lambda d=data: f.write(d), len(data), len(data), zlib.crc32(data), 0)
        csize = len(block) * count + len(tail)

        def write_bomb():
            for _ in range(count):
                f.write(block)
            f.write(tail)
        add(name, write_bomb, csize, size, crc, 8)
        cd_start = f.tell()
        for n, cs, us, cr, method, offset in entries:
            zip64 = us >= 0xFFFFFFFF or cs >= 0xFFFFFFFF
            extra = struct.pack("<HHQQ", 1, 16, us, cs) if zip64 else b""
            f.write(struct.pack("<IHHHHHHIIIHHHHHII", 0x02014B50, 45, 45, 0, method, 0, 0, cr,
                                0xFFFFFFFF if zip64 else cs, 0xFFFFFFFF if zip64 else us,
                                len(n), len(extra), 0, 0, 0, 0, offset))
            f.write(n + extra)
        cd_size = f.tell() - cd_start
        f.write(struct.pack("<IHHHHIIH", 0x06054B50, 0, 0, len(entries), len(entries), cd_size,
                            cd_start, 0))
    return "bomb.3mf"


def gltf_fifo_buffer(dir_):
    """a glTF whose buffer uri names a FIFO beside it"""
    fifo = os.path.join(dir_, "buffer.bin")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "tri", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": "buffer.bin"}],
    }
    with open(os.path.join(dir_, "fifo_buffer.gltf"), "w") as f:
        json.dump(doc, f)
    return "fifo_buffer.gltf"


def obj_fifo_mtllib(dir_):
    """an OBJ whose mtllib names a FIFO beside it"""
    fifo = os.path.join(dir_, "part.mtl")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    with open(os.path.join(dir_, "fifo_mtllib.obj"), "w") as f:
        f.write("mtllib part.mtl\n" + CUBE_OBJ)
    return "fifo_mtllib.obj"


CASES = {
    "gltf_deep_nodes": gltf_deep_nodes,
    "3mf_missing_model": threemf_missing_model,
    "3mf_zip_bomb": threemf_zip_bomb,
    "gltf_fifo_buffer": gltf_fifo_buffer,
    "obj_fifo_mtllib": obj_fifo_mtllib,
}


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in CASES:
        sys.exit(__doc__)
    dir_ = sys.argv[2]
    os.makedirs(dir_, exist_ok=True)
    name = CASES[sys.argv[1]](dir_)
    scene = os.path.join(dir_, sys.argv[1] + ".toml")
    with open(scene, "w") as f:
        f.write('# item 11: a hostile mesh file as a part\n\n[[part]]\nname = "hostile"\n'
                'file = "%s"\nbody = "hub"\n' % name)
    print(scene)


if __name__ == "__main__":
    main()
