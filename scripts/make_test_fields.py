#!/usr/bin/python3
"""Writes the field files the tests read (tests/data/, doc/inputs.md).

    scripts/make_test_fields.py [build/sarcomere] [tests/data]

From the export of the Land et al. 2015 Problem 3 coarse mesh
(sarcomere tests/land2015_problem3_coarse.prm --write-mesh ...) it writes the
helix fibres at the mesh vertices as
  problem3_fibres.txt        text, in vertex order, 17 significant digits;
  problem3_fibres.vtu        VTU, inline base64, zlib-compressed, points in a
                             permuted order (matched by coordinates);
  problem3_fibres.xdmf/.h5   XDMF with HDF5 heavy data (dolfinx's layout:
                             mesh grid, facet tags, a function grid);
  encodings/*.vtu            the same points and arrays in every VTU
                             encoding (ascii, binary, appended raw/base64,
                             with and without zlib, UInt32/UInt64 headers);
  bad/*                      small broken files for the error tests.
Needs Debian's python3-numpy and python3-h5py.
"""
import base64
import os
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zlib

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

VTK_TYPES = {np.dtype("float64"): "Float64", np.dtype("float32"): "Float32",
             np.dtype("int64"): "Int64", np.dtype("int32"): "Int32",
             np.dtype("uint8"): "UInt8", np.dtype("uint32"): "UInt32"}


def read_export(path):
    """Points, cells (VTK type, connectivity) and arrays of an ascii VTU."""
    piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")

    def values(node):
        return np.array(node.text.split(), dtype=float)

    points = values(piece.find("Points/DataArray")).reshape(-1, 3)
    cells = {a.get("Name"): values(a).astype(np.int64)
             for a in piece.find("Cells")}
    point_data = {a.get("Name"): values(a).reshape(
        -1, int(a.get("NumberOfComponents"))) for a in piece.find("PointData")}
    return points, cells, point_data


def binary_block(data, header, compress):
    """The bytes of one binary DataArray: header and (zlib) data."""
    raw = data.tobytes()
    code = "<I" if header == "UInt32" else "<Q"
    if not compress:
        return struct.pack(code, len(raw)), raw
    block_size = 256  # small, so that the tests see several blocks
    blocks = [raw[i:i + block_size] for i in range(0, len(raw), block_size)]
    compressed = [zlib.compress(b) for b in blocks]
    last = len(blocks[-1]) if len(blocks[-1]) != block_size else 0
    head = struct.pack("<" + code[1] * (3 + len(blocks)), len(blocks),
                       block_size, last, *[len(c) for c in compressed])
    return head, b"".join(compressed)


def write_vtu(path, points, conn, offsets, types, point_data, cell_data,
              fmt="binary", compress=False, header="UInt32",
              encoding="raw"):
    """A VTU in the given encoding: fmt ascii, binary or appended (raw or
    base64), optionally zlib-compressed, with UInt32 or UInt64 headers."""
    appended = []
    offset = [0]

    def array(name, data, components):
        data = np.ascontiguousarray(data)
        attributes = 'type="%s" Name="%s" NumberOfComponents="%d"' % (
            VTK_TYPES[data.dtype], name, components)
        if fmt == "ascii":
            text = " ".join(repr(float(v)) if data.dtype.kind == "f"
                            else str(int(v)) for v in data.ravel())
            return '<DataArray %s format="ascii">%s</DataArray>\n' % (
                attributes, text)
        head, body = binary_block(data, header, compress)
        if fmt == "binary":  # header and data encoded separately, as VTK does
            text = (base64.b64encode(head) + base64.b64encode(body)).decode()
            return '<DataArray %s format="binary">%s</DataArray>\n' % (
                attributes, text)
        chunk = head + body if encoding == "raw" else (
            base64.b64encode(head) + base64.b64encode(body))
        line = '<DataArray %s format="appended" offset="%d"/>\n' % (
            attributes, offset[0])
        appended.append(chunk)
        offset[0] += len(chunk)
        return line

    xml = ['<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" '
           'version="1.0" byte_order="LittleEndian" header_type="%s"%s>\n'
           % (header, ' compressor="vtkZLibDataCompressor"' if compress
              else ""), "<UnstructuredGrid>\n",
           '<Piece NumberOfPoints="%d" NumberOfCells="%d">\n'
           % (len(points), len(types)), "<Points>\n",
           array("Points", points, 3), "</Points>\n<Cells>\n",
           array("connectivity", conn, 1), array("offsets", offsets, 1),
           array("types", types, 1), "</Cells>\n<PointData>\n"]
    xml += [array(n, v, v.shape[1] if v.ndim > 1 else 1)
            for n, v in point_data.items()]
    xml += ["</PointData>\n<CellData>\n"]
    xml += [array(n, v, v.shape[1] if v.ndim > 1 else 1)
            for n, v in cell_data.items()]
    xml += ["</CellData>\n</Piece>\n</UnstructuredGrid>\n"]
    out = "".join(xml).encode()
    if fmt == "appended":
        out += ('<AppendedData encoding="%s">\n_' % encoding).encode()
        out += b"".join(appended) + b"\n</AppendedData>\n"
    out += b"</VTKFile>\n"
    with open(path, "wb") as f:
        f.write(out)


def write_xdmf(path, points, hexes, point_data, faces, face_tags, h5_name):
    """dolfinx's layout: the mesh grid with the fibres, a facet-tag grid, and
    a function grid (xi:include of the mesh) in a temporal collection."""
    with h5py.File(os.path.join(os.path.dirname(path), h5_name), "w") as h5:
        h5["Mesh/geometry"] = points
        h5["Mesh/topology"] = hexes
        h5["MeshTags/topology"] = faces
        h5["MeshTags/values"] = face_tags
        for name, values in point_data.items():
            h5["Function/" + name] = values

    def item(dataset, shape, number="Float", precision=8):
        return ('<DataItem Dimensions="%s" NumberType="%s" Precision="%d" '
                'Format="HDF">%s:/%s</DataItem>'
                % (" ".join(map(str, shape)), number, precision, h5_name,
                   dataset))

    fibres = point_data["fibres"]
    td = point_data["depolarization_time"]
    text = """<?xml version="1.0"?>
<!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" []>
<Xdmf Version="3.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <Domain>
    <Grid Name="mesh" GridType="Uniform">
      <Topology TopologyType="Hexahedron" NumberOfElements="%d" NodesPerElement="8">
        %s
      </Topology>
      <Geometry GeometryType="XYZ">
        %s
      </Geometry>
      <Attribute Name="fibres" AttributeType="Vector" Center="Node">
        %s
      </Attribute>
      <Attribute Name="label" AttributeType="Scalar" Center="Node">
        <DataItem Dimensions="%d" NumberType="Int" Format="XML">%s</DataItem>
      </Attribute>
    </Grid>
    <Grid Name="facet_tags" GridType="Uniform">
      <xi:include xpointer="xpointer(/Xdmf/Domain/Grid[@Name='mesh']/Geometry)"/>
      <Topology TopologyType="Quadrilateral" NumberOfElements="%d" NodesPerElement="4">
        %s
      </Topology>
      <Attribute Name="facet_tags" AttributeType="Scalar" Center="Cell">
        %s
      </Attribute>
    </Grid>
    <Grid Name="TimeSeries_Td" GridType="Collection" CollectionType="Temporal">
      <Grid Name="Td" GridType="Uniform">
        <xi:include xpointer="xpointer(/Xdmf/Domain/Grid[@Name='mesh']/Geometry)"/>
        <xi:include xpointer="xpointer(/Xdmf/Domain/Grid[@Name='mesh']/Topology)"/>
        <Time Value="0"/>
        <Attribute Name="depolarization_time" AttributeType="Scalar" Center="Node">
          %s
        </Attribute>
      </Grid>
    </Grid>
  </Domain>
</Xdmf>
""" % (len(hexes), item("Mesh/topology", hexes.shape, "Int"),
       item("Mesh/geometry", points.shape),
       item("Function/fibres", fibres.shape),
       len(points), " ".join(str(i % 7) for i in range(len(points))),
       len(faces), item("MeshTags/topology", faces.shape, "Int"),
       item("MeshTags/values", face_tags.shape, "Int", 4),
       item("Function/depolarization_time", td.shape))
    with open(path, "w") as f:
        f.write(text)


def main():
    executable = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                                 os.path.join(ROOT, "build", "sarcomere"))
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else
                          os.path.join(ROOT, "tests", "data"))
    for sub in ("", "encodings", "bad"):
        os.makedirs(os.path.join(out, sub), exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        export = os.path.join(tmp, "problem3.vtu")
        subprocess.run([executable, os.path.join(
            ROOT, "tests", "land2015_problem3_coarse.prm"), "--write-mesh",
            export], check=True, cwd=tmp)
        points, cells, point_data = read_export(export)

    fibres = point_data["fibres"]
    with open(os.path.join(out, "problem3_fibres.txt"), "w") as f:
        f.write("# Land 2015 Problem 3 coarse: helix fibres per vertex\n")
        for v in fibres:
            f.write(" ".join("%.17g" % c for c in v) + "\n")

    # The volume cells and the boundary faces, on points in a permuted
    # order: file point i is mesh vertex order[i].
    order = np.random.default_rng(2025).permutation(len(points))
    new_index = np.empty_like(order)
    new_index[order] = np.arange(len(order))
    offsets = cells["offsets"]
    starts = np.concatenate([[0], offsets[:-1]])
    conn = new_index[cells["connectivity"]]
    hexes = np.array([conn[s:e] for s, e, t in
                      zip(starts, offsets, cells["types"]) if t == 12])
    faces = np.array([conn[s:e] for s, e, t in
                      zip(starts, offsets, cells["types"]) if t == 9])
    n_cells = len(hexes)
    p_points = points[order]
    p_fibres = fibres[order]
    td = np.linspace(0, 0.1, len(points))[order]
    label = (np.arange(len(points)) % 7).astype(np.uint8)
    hex_conn = hexes.ravel().astype(np.int64)
    hex_offsets = 8 * np.arange(1, n_cells + 1, dtype=np.int64)
    hex_types = np.full(n_cells, 12, dtype=np.uint8)

    write_vtu(os.path.join(out, "problem3_fibres.vtu"), p_points, hex_conn,
              hex_offsets, hex_types, {"fibres": p_fibres}, {},
              fmt="binary", compress=True)
    write_xdmf(os.path.join(out, "problem3_fibres.xdmf"), p_points, hexes,
               {"fibres": p_fibres, "depolarization_time": td}, faces,
               np.arange(len(faces), dtype=np.int32) % 3, "problem3_fibres.h5")

    # Every encoding, the same arrays (fibres in Float64 and Float32).
    point_arrays = {"fibres": p_fibres, "fibres32": p_fibres.astype(np.float32),
                    "depolarization_time": td, "label": label}
    cell_arrays = {"material": (np.arange(n_cells) % 4).astype(np.int32)}
    encodings = [("ascii", "ascii", False, "UInt32", "raw"),
                 ("binary", "binary", False, "UInt64", "raw"),
                 ("binary_zlib", "binary", True, "UInt32", "raw"),
                 ("appended_raw", "appended", False, "UInt32", "raw"),
                 ("appended_raw_zlib", "appended", True, "UInt64", "raw"),
                 ("appended_base64", "appended", False, "UInt64", "base64"),
                 ("appended_base64_zlib", "appended", True, "UInt32",
                  "base64")]
    for name, fmt, compress, header, encoding in encodings:
        write_vtu(os.path.join(out, "encodings", name + ".vtu"), p_points,
                  hex_conn, hex_offsets, hex_types, point_arrays, cell_arrays,
                  fmt=fmt, compress=compress, header=header,
                  encoding=encoding)

    # Broken files: one hexahedron.
    cube = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1],
                     [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=float)
    one = (np.arange(8, dtype=np.int64), np.array([8], dtype=np.int64),
           np.array([12], dtype=np.uint8))
    bad = os.path.join(out, "bad")
    nan_fibres = np.tile([1.0, 0.0, 0.0], (8, 1))
    nan_fibres[5, 1] = np.nan
    write_vtu(os.path.join(bad, "nan.vtu"), cube, *one,
              {"fibres": nan_fibres}, {}, fmt="ascii")
    path = os.path.join(bad, "truncated.vtu")
    write_vtu(path, cube, *one, {"fibres": np.tile([1.0, 0, 0], (8, 1))},
              {}, fmt="appended", compress=True)
    with open(path, "rb") as f:
        data = f.read()
    with open(path, "wb") as f:  # cut in the middle of the last array
        f.write(data[:len(data) - 60])
    path = os.path.join(bad, "corrupt_zlib.vtu")
    write_vtu(path, cube, *one, {"fibres": np.tile([1.0, 0, 0], (8, 1))},
              {}, fmt="appended", compress=True)
    with open(path, "rb") as f:
        data = bytearray(f.read())
    data[len(data) - 40:len(data) - 30] = b"\x00" * 10  # inside zlib data
    with open(path, "wb") as f:
        f.write(bytes(data))
    short = ET.parse(os.path.join(bad, "nan.vtu"))
    for a in short.getroot().iter("DataArray"):
        if a.get("Name") == "fibres":  # one tuple too few
            a.text = " ".join(a.text.split()[:-3]).replace("nan", "0.0")
    short.write(os.path.join(bad, "short_array.vtu"))
    with open(os.path.join(bad, "missing_h5.xdmf"), "w") as f:
        f.write(open(os.path.join(out, "problem3_fibres.xdmf")).read()
                .replace("problem3_fibres.h5", "missing.h5"))

    total = sum(os.path.getsize(os.path.join(d, f))
                for d, _, files in os.walk(out) for f in files)
    print("wrote %s: %d bytes" % (out, total))


if __name__ == "__main__":
    main()
