"""Writes one bifurcating centreline with VTK's own writers in every form
3dgen reads: tests/vtk_writers.sh then requires the same mesh from each.

usage: python3 tests/vtk_write.py DIR
Exit 77 (skipped) when the vtk module is missing (Debian: python3-vtk9).
"""
import os
import sys

try:
    import vtk
except ImportError:
    print("skipped: python3 cannot import vtk (Debian: apt-get install python3-vtk9)")
    sys.exit(77)


def centreline(branch_data=False):
    """Two centrelines as VMTK writes them: each from the inlet to one
    outlet, each with its own copy of the shared trunk. With branch_data,
    split at the bifurcation as vmtkbranchextractor does (GroupIds,
    CenterlineIds, Blanking), the trunk once per centreline."""
    # Eighths and thirty-seconds only: exact in binary, so that ASCII and
    # binary files hold the same numbers.
    trunk = [(0.0, 0.0, 0.25 * i) for i in range(9)]
    left = [(-0.375 * i, 0.0, 2.0 + 0.25 * i) for i in range(1, 8)]
    right = [(0.3125 * i, 0.125 * i, 2.0 + 0.25 * i) for i in range(1, 8)]
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    radius = vtk.vtkDoubleArray()
    radius.SetName("MaximumInscribedSphereRadius")
    extra = vtk.vtkFloatArray()  # another point array, with three components
    extra.SetName("FrenetTangent")
    extra.SetNumberOfComponents(3)
    lines = vtk.vtkCellArray()
    groups = vtk.vtkIntArray()
    groups.SetName("GroupIds")
    ids = vtk.vtkIntArray()
    ids.SetName("CenterlineIds")
    blank = vtk.vtkIntArray()
    blank.SetName("Blanking")

    def add(points, r0):
        first = pts.GetNumberOfPoints()
        for k, p in enumerate(points):
            pts.InsertNextPoint(*p)
            radius.InsertNextValue(r0 - 0.03125 * k)
            extra.InsertNextTuple3(0.0, 0.0, 1.0)
        return list(range(first, first + len(points)))

    def cell(point_ids, group, cl):
        lines.InsertNextCell(len(point_ids))
        for i in point_ids:
            lines.InsertCellPoint(i)
        groups.InsertNextValue(group)
        ids.InsertNextValue(cl)
        blank.InsertNextValue(0)

    for cl, branch in enumerate((left, right)):
        if branch_data:
            t = add(trunk, 1.0)
            cell(t, 0, cl)
            b = add([trunk[-1]] + branch, 0.75)
            cell(b, 1 + cl, cl)
        else:
            cell(add(trunk + branch, 1.0), 0, cl)
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    pd.SetLines(lines)
    pd.GetPointData().AddArray(radius)
    pd.GetPointData().AddArray(extra)
    if branch_data:
        for a in (groups, ids, blank):
            pd.GetCellData().AddArray(a)
    # A vertex cell, so that the cell data's order (vertices first) matters.
    verts = vtk.vtkCellArray()
    verts.InsertNextCell(1)
    verts.InsertCellPoint(0)
    pd.SetVerts(verts)
    for a in (groups, ids, blank):
        if branch_data:
            a.InsertValue(a.GetNumberOfTuples(), 0)
    if branch_data:  # the vertex comes first in the cell order: move its values there
        for a in (groups, ids, blank):
            n = a.GetNumberOfTuples()
            values = [a.GetValue(i) for i in range(n - 1)]
            a.SetValue(0, -1)
            for i, v in enumerate(values):
                a.SetValue(i + 1, v)
    return pd


def write_all(out, pd, tag):
    legacy = vtk.vtkPolyDataWriter()
    legacy.SetInputData(pd)
    versions = [42, 51] if hasattr(legacy, "SetFileVersion") else [0]
    for version in versions:
        for binary in (0, 1):
            if version:
                legacy.SetFileVersion(version)
            legacy.SetFileType(vtk.VTK_BINARY if binary else vtk.VTK_ASCII)
            legacy.SetFileName(os.path.join(out, "%s-legacy%s-%s.vtk" % (tag, version or "", "binary" if binary else "ascii")))
            legacy.Write()
    xml = vtk.vtkXMLPolyDataWriter()
    xml.SetInputData(pd)
    modes = [("ascii", None), ("binary", None), ("appended-raw", False), ("appended-base64", True)]
    for mode, encode in modes:
        for compressor in ("none", "zlib"):
            for header in (32, 64):
                if mode == "ascii" and (compressor == "zlib" or header == 64):
                    continue
                if mode == "ascii":
                    xml.SetDataModeToAscii()
                elif mode == "binary":
                    xml.SetDataModeToBinary()
                else:
                    xml.SetDataModeToAppended()
                    if encode:
                        xml.EncodeAppendedDataOn()
                    else:
                        xml.EncodeAppendedDataOff()
                if compressor == "zlib":
                    xml.SetCompressorTypeToZLib()
                    xml.SetBlockSize(64)  # several blocks, the last one shorter
                else:
                    xml.SetCompressorTypeToNone()
                if header == 64:
                    xml.SetHeaderTypeToUInt64()
                else:
                    xml.SetHeaderTypeToUInt32()
                xml.SetFileName(os.path.join(out, "%s-xml-%s-%s-%d.vtp" % (tag, mode, compressor, header)))
                xml.Write()


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    write_all(out, centreline(False), "whole")
    write_all(out, centreline(True), "branches")
    print("vtk %s" % vtk.vtkVersion.GetVTKVersion())


main()
