#!/usr/bin/python3
"""Check that ParaView's readers read the clouds written by libcoupling.

Usage: readWithVtk.py <case> <time> <cloudName> <vtpFile> <expected>

<expected>: text file, first line the particle count n, then n lines
"id d" (any order). Checks, with VTK's vtkOpenFOAMReader on <case> at
<time>, that the lagrangian cloud has n particles with the expected d per
id (float32 precision: the reader converts to float); and with
vtkXMLPolyDataReader on <vtpFile> the same, exactly. Exit status 0 on
success, 1 with a message otherwise.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(msg):
    print("readWithVtk.py: FAILED: " + msg)
    sys.exit(1)


def check(name, ids, d, expected):
    if len(ids) != len(expected):
        fail("%s: %d particles, expected %d" % (name, len(ids), len(expected)))
    got = dict(zip(ids.astype(np.int64).tolist(), d.tolist()))
    if set(got) != set(expected):
        fail("%s: ids differ from the expected ids" % name)
    return np.array([got[i] for i in sorted(expected)]), \
        np.array([expected[i] for i in sorted(expected)])


def readFoam(case, time, cloudName):
    foamFile = os.path.join(case, "case.foam")
    open(foamFile, "a").close()
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(foamFile)
    r.UpdateInformation()
    r.ReadZonesOff()
    r.EnableAllLagrangianArrays()
    r.DisableAllPatchArrays()
    target = "lagrangian/" + cloudName
    names = [r.GetPatchArrayName(i) for i in range(r.GetNumberOfPatchArrays())]
    if target not in names:
        fail("vtkOpenFOAMReader lists no %s (has %s)" % (target, names))
    r.SetPatchArrayStatus(target, 1)
    r.UpdateTimeStep(time)
    r.Update()
    it = r.GetOutput().NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        ds = it.GetCurrentDataObject()
        name = it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())
        if name == cloudName and ds.IsA("vtkPolyData"):
            return ds
        it.GoToNextItem()
    fail("vtkOpenFOAMReader output has no polydata " + cloudName)


def arrays(ds, name, fields):
    pd = ds.GetPointData()
    out = []
    for f in fields:
        a = pd.GetArray(f)
        if a is None:
            fail("%s: no point array %s" % (name, f))
        out.append(vtk_to_numpy(a))
    return out


def main():
    if len(sys.argv) != 6:
        fail("usage: readWithVtk.py <case> <time> <cloudName> <vtp> <expected>")
    case, time, cloudName, vtp, expFile = sys.argv[1:]
    with open(expFile) as f:
        n = int(f.readline())
        expected = {}
        for line in f:
            i, d = line.split()
            expected[int(i)] = float(d)
    if len(expected) != n:
        fail("expected file lists %d ids, header %d" % (len(expected), n))

    ds = readFoam(case, float(time), cloudName)
    ids, d, U, phase = arrays(ds, "foam", ["id", "d", "U", "phase"])
    got, want = check("vtkOpenFOAMReader", ids, d, expected)
    if not np.allclose(got, want, rtol=1e-6, atol=0):
        fail("vtkOpenFOAMReader: d differs, max rel err %g"
             % np.max(np.abs(got/want - 1)))
    print("vtkOpenFOAMReader: %d particles, d ok" % ds.GetNumberOfPoints())

    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(vtp)
    r.Update()
    out = r.GetOutput()
    if out.GetNumberOfPoints() != n or out.GetNumberOfVerts() != n:
        fail("vtp: %d points %d verts, expected %d"
             % (out.GetNumberOfPoints(), out.GetNumberOfVerts(), n))
    ids, d, U, omega, mass, phase = arrays(
        out, "vtp", ["id", "d", "U", "omega", "mass", "phase"])
    if U.shape != (n, 3) or omega.shape != (n, 3):
        fail("vtp: U or omega not 3-vectors")
    got, want = check("vtkXMLPolyDataReader", ids, d, expected)
    if not np.array_equal(got, want):
        fail("vtkXMLPolyDataReader: d differs")
    print("vtkXMLPolyDataReader: %d particles, d exact" % n)
    return 0


if __name__ == "__main__":
    sys.exit(main())
