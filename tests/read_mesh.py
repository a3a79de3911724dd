#!/usr/bin/env python3
"""An independent reader of 3Dgen's mesh exports (OBJ, binary PLY, binary
STL), written from the formats' specifications. Prints one line:
vertices N triangles M v0 X Y Z vlast X Y Z face0 A B C [rgb0 R G B]"""
import struct
import sys


def read_obj(path):
    v, f = [], []
    normals = 0
    for line in open(path):
        parts = line.split()
        if not parts or parts[0].startswith('#'):
            continue
        if parts[0] == 'v':
            v.append(tuple(float(x) for x in parts[1:4]))
        elif parts[0] == 'vn':
            normals += 1
        elif parts[0] == 'f':
            f.append(tuple(int(p.split('/')[0]) - 1 for p in parts[1:4]))
    assert normals == len(v), "one normal per vertex"
    return v, f, None


def read_ply(path):
    data = open(path, 'rb').read()
    end = data.index(b'end_header\n') + len(b'end_header\n')
    header = data[:end].decode('ascii').split('\n')
    assert header[0] == 'ply' and header[1] == 'format binary_little_endian 1.0'
    nv = nf = 0
    props = []
    for line in header:
        p = line.split()
        if p[:2] == ['element', 'vertex']:
            nv = int(p[2])
        elif p[:2] == ['element', 'face']:
            nf = int(p[2])
        elif p[:1] == ['property'] and p[1] != 'list':
            props.append((p[1], p[2]))
    assert [n for _, n in props] == ['x', 'y', 'z', 'nx', 'ny', 'nz', 'red', 'green', 'blue']
    off = end
    v, rgb = [], []
    for _ in range(nv):
        x = struct.unpack_from('<6f3B', data, off)
        off += 27
        v.append(x[0:3])
        rgb.append(x[6:9])
    f = []
    for _ in range(nf):
        n, a, b, c = struct.unpack_from('<B3i', data, off)
        assert n == 3
        off += 13
        f.append((a, b, c))
    assert off == len(data)
    return v, f, rgb


def read_stl(path):
    data = open(path, 'rb').read()
    (n,) = struct.unpack_from('<I', data, 80)
    assert len(data) == 84 + 50 * n
    v, f = [], []
    for i in range(n):
        vals = struct.unpack_from('<12fH', data, 84 + 50 * i)
        for k in range(3):
            v.append(vals[3 + 3 * k:6 + 3 * k])
        f.append((3 * i, 3 * i + 1, 3 * i + 2))
    return v, f, None


def main():
    path = sys.argv[1]
    reader = {'obj': read_obj, 'ply': read_ply, 'stl': read_stl}[path.rsplit('.', 1)[1]]
    v, f, rgb = reader(path)
    out = ['vertices', str(len(v)), 'triangles', str(len(f))]
    out += ['v0'] + ['%.5f' % x for x in v[0]] + ['vlast'] + ['%.5f' % x for x in v[-1]]
    out += ['face0'] + [str(x) for x in f[0]]
    if rgb:
        out += ['rgb0'] + [str(x) for x in rgb[0]]
    print(' '.join(out))


main()
