#!/usr/bin/python3
"""Check that ParaView's readers read what a tutorial wrote.

- vtkOpenFOAMReader (the reader ParaView's built-in OpenFOAM reader uses)
  on the latest written time: the lagrangian cloud has as many particles as
  the positions file and carries the fields d and U;
- a coupled case (alpha written): the same reader's internal mesh carries
  the gas fields p, U and alpha on every cell;
- vtkXMLPolyDataReader on every .vtp of VTK/<cloud>.pvd (a parallel run's
  .pvtp with vtkXMLPPolyDataReader), checked against the .pvd's list
  (times ascending, files present, same count as the lagrangian cloud at
  the latest time);
- log.dpmHopperFoam: no particle was lost (left the domain away from an
  outlet): the summary's lost count is zero at every report.

usage: checkOutput.py caseDir [cloudName]     exit status 1 on failure
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(msg):
    print("checkOutput.py: FAILED: " + msg)
    sys.exit(1)


def latest_time(case, cloud):
    times = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if t > 0 and os.path.isfile(os.path.join(case, d, "lagrangian", cloud,
                                                 "positions")):
            times.append((t, d))
    if not times:
        fail("no written time with lagrangian/%s/positions" % cloud)
    return max(times)


def count_positions(path):
    """Number of particles from the positions header (ascii or binary)."""
    with open(path, "rb") as f:
        data = f.read()
    body = data[data.index(b"}", data.index(b"FoamFile")) + 1:]
    for tok in body.split():
        if tok.startswith(b"//"):
            continue
        if tok.isdigit():
            return int(tok)
    fail("cannot read the particle count of " + path)


def lagrangian_block(output, cloud):
    """The cloud's polydata inside the reader's multiblock output."""
    it = output.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())
        if name == cloud:
            return it.GetCurrentDataObject()
        it.GoToNextItem()
    return None


def check_no_loss(case):
    """Zero lost particles in every summary line of log.dpmHopperFoam."""
    log = os.path.join(case, "log.dpmHopperFoam")
    if not os.path.isfile(log):
        fail("no " + log)
    counts = []
    with open(log) as f:
        for line in f:
            m = re.search(r"particles lost \(left the domain away from an "
                          r"outlet\): (\d+)", line)
            if m:
                counts.append(int(m.group(1)))
    if not counts:
        fail(log + " has no lost-particle summary")
    if max(counts) != 0:
        fail("%d particles left the domain away from an outlet (%s)"
             % (max(counts), log))
    return len(counts)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    case = os.path.abspath(sys.argv[1])
    cloud = sys.argv[2] if len(sys.argv) > 2 else "demCloud"
    nReports = check_no_loss(case)
    t, tname = latest_time(case, cloud)
    n = count_positions(os.path.join(case, tname, "lagrangian", cloud,
                                     "positions"))
    foam = os.path.join(case, "checkOutput.foam")
    open(foam, "w").close()
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(foam)
    r.UpdateInformation()
    r.SetReadZones(0)
    r.EnableAllLagrangianArrays()
    r.EnableAllPatchArrays()
    r.GetOutputInformation(0).Set(
        vtk.vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP(), t)
    r.Update()
    block = lagrangian_block(r.GetOutput(), cloud)
    gas = None
    if os.path.isfile(os.path.join(case, tname, "alpha")):
        gas = lagrangian_block(r.GetOutput(), "internalMesh")
        if gas is None:
            fail("vtkOpenFOAMReader found no internalMesh at t = " + tname)
        for field in ("p", "U", "alpha"):
            if gas.GetCellData().GetArray(field) is None:
                fail("vtkOpenFOAMReader: no gas field %s at t = %s"
                     % (field, tname))
        print("checkOutput.py: t = %s: gas fields p, U, alpha on %d cells "
              "read by vtkOpenFOAMReader" % (tname, gas.GetNumberOfCells()))
    os.remove(foam)
    if block is None:
        fail("vtkOpenFOAMReader found no lagrangian block %s at t = %s"
             % (cloud, tname))
    if block.GetNumberOfPoints() != n:
        fail("vtkOpenFOAMReader read %d particles, positions has %d"
             % (block.GetNumberOfPoints(), n))
    for field in ("d", "U"):
        if block.GetPointData().GetArray(field) is None:
            fail("vtkOpenFOAMReader: no field %s in the cloud" % field)
    d = vtk_to_numpy(block.GetPointData().GetArray("d"))
    if n and not (d > 0).all():
        fail("non-positive diameters read back")

    pvd = os.path.join(case, "VTK", cloud + ".pvd")
    if not os.path.isfile(pvd):
        fail("no " + pvd)
    sets = list(ET.parse(pvd).getroot().iter("DataSet"))
    if not sets:
        fail(pvd + " lists no data set")
    steps = [float(s.get("timestep")) for s in sets]
    if steps != sorted(steps):
        fail(pvd + ": times not ascending")
    for s in sets:
        vtp = os.path.join(case, "VTK", s.get("file"))
        x = (vtk.vtkXMLPPolyDataReader() if vtp.endswith(".pvtp")
             else vtk.vtkXMLPolyDataReader())
        x.SetFileName(vtp)
        x.Update()
        if not os.path.isfile(vtp) or x.GetErrorCode():
            fail("cannot read " + vtp)
    last = x.GetOutput()
    if abs(steps[-1] - t) < 1e-9 and last.GetNumberOfPoints() != n:
        fail("last .vtp has %d points, the cloud %d"
             % (last.GetNumberOfPoints(), n))
    for field in ("d", "U"):
        if last.GetPointData().GetArray(field) is None:
            fail("no %s in the last .vtp" % field)
    print("checkOutput.py: t = %s: %d particles with d and U read by "
          "vtkOpenFOAMReader; %d .vtp files of %s read back; no particle "
          "lost in %d reports" % (tname, n, len(sets), os.path.basename(pvd),
                                  nReports))


if __name__ == "__main__":
    main()
