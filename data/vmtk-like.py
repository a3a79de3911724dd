#!/usr/bin/env python3
"""Writes data/vmtk-like.vtp: a made-up bifurcating vessel whose centreline
is as dense and noisy as VMTK's vmtkcenterlines makes them, in VTK's XML
PolyData format with VMTK's radius array (MaximumInscribedSphereRadius).

    python3 data/vmtk-like.py > data/vmtk-like.vtp

Two centrelines run from one inlet, each repeating the shared trunk, as
VMTK writes them: a trunk along z of radius 4.5 narrowing to 4, then a
branch to either side curving away (x = t^2 / 16, a bend radius of 8 at
its start) and narrowing to 2.2. Points are 0.035 apart, under 1% of the
radius, each off the line by up to 0.005 in x and y and 0.002 in z (a
fixed linear congruential generator): the rows that fold a ring-per-row
tube (docs/usage.md, "Resampling"). Only +, -, *, / are used and every
number is printed to 4 decimals, so the file is the same on any machine
(tests/test_resample.c checks that).
"""

import sys

STEP = 0.035
TRUNK = 500
BRANCH = 450


class Random:
    """Knuth's MMIX linear congruential generator: numbers in [-1, 1)."""

    def __init__(self, seed):
        self.state = seed

    def next(self):
        self.state = (self.state * 6364136223846793005 + 1442695040888963407) % (1 << 64)
        return (self.state >> 11) / float(1 << 52) - 1.0


def centreline(side, rng):
    """The points and radii of the centreline through branch side (+1 or -1)."""
    points, radii = [], []
    for i in range(TRUNK + BRANCH):
        z = STEP * i
        if i < TRUNK:
            x, y, r = 0.0, 0.0, 4.5 - 0.5 * i / TRUNK
        else:
            t = STEP * (i - TRUNK)
            x, y, r = side * t * t / 16.0, t * t * t / 400.0, 4.0 - 1.8 * (i - TRUNK) / BRANCH
        points.append((x + 0.005 * rng.next(), y + 0.005 * rng.next(), z + 0.002 * rng.next()))
        radii.append(r)
    return points, radii


def rows(values, per_line):
    text = []
    for k in range(0, len(values), per_line):
        text.append("          " + " ".join(values[k:k + per_line]))
    return "\n".join(text)


def main():
    rng = Random(2003)
    points, radii = [], []
    for side in (1, -1):
        p, r = centreline(side, rng)
        points += p
        radii += r
    n, per = len(points), TRUNK + BRANCH
    out = sys.stdout
    out.write('<?xml version="1.0"?>\n')
    out.write("<!-- Made by data/vmtk-like.py: two centrelines of a bifurcating vessel, as dense\n"
              "     and noisy as VMTK's (0.035 apart against a radius of 2.2 to 4.5). -->\n")
    out.write('<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt32">\n')
    out.write("  <PolyData>\n")
    out.write('    <Piece NumberOfPoints="%d" NumberOfVerts="0" NumberOfLines="2" NumberOfStrips="0" '
              'NumberOfPolys="0">\n' % n)
    out.write('      <PointData Scalars="MaximumInscribedSphereRadius">\n')
    out.write('        <DataArray type="Float64" Name="MaximumInscribedSphereRadius" format="ascii">\n')
    out.write(rows(["%.4f" % r for r in radii], 10) + "\n")
    out.write("        </DataArray>\n      </PointData>\n      <Points>\n")
    out.write('        <DataArray type="Float32" Name="Points" NumberOfComponents="3" format="ascii">\n')
    out.write(rows(["%.4f %.4f %.4f" % p for p in points], 3) + "\n")
    out.write("        </DataArray>\n      </Points>\n      <Lines>\n")
    out.write('        <DataArray type="Int32" Name="connectivity" format="ascii">\n')
    out.write(rows([str(k) for k in range(n)], 20) + "\n")
    out.write("        </DataArray>\n")
    out.write('        <DataArray type="Int32" Name="offsets" format="ascii">\n')
    out.write("          %d %d\n" % (per, n))
    out.write("        </DataArray>\n      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n")


if __name__ == "__main__":
    main()
