#!/usr/bin/python3
"""Where the air goes while the hopper drains, and what it does at the orifice.

Reads the gas fields of the coupled case (OpenFOAM reader of VTK) at the
write times in [tMin, tMax] and reports, averaged over those times:
- the gas volume flow (superficial, alpha U . S) in through the rim `top`
  and through `outlet`, each split into what enters and what leaves;
- the gas volume flow through the outlet tube's cross-section (at zTube,
  the cells the plane cuts), split into what goes up and what goes down;
- along the orifice column (cells within the orifice radius of the axis),
  the gas pressure less its hydrostatic part, alpha and the gas velocity;
- the pressure gradient across the orifice and the hydrodynamic correction
  of the rate it implies (Nedderman 1992: effective gravity
  g + (1/rho_b) dP/dz at the orifice, rate x sqrt(1 + dP/dz/(rho_b g)));
- if the cloud was written (VTK/demCloud.pvd), the beads' and the gas's
  mean vertical velocity in the tube (z within 0.5 mm of zTube), their
  slip (the velocity of Carleton's drag, who takes the gas at rest).

usage: airAtOrifice.py case [--tMin s] [--tMax s] [--rhoGas kg/m3]
       [--rhoSolid kg/m3] [--zOrifice m] [--rOrifice m] [--zTube m]
Writes <case>/airAtOrifice.png, <case>/airAtOrifice_summary.txt and the
column's profile <case>/airAtOrifice_column.txt.
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def block(mb, name):
    """The dataset of the reader's output whose block name is name"""
    it = mb.NewIterator()
    it.UnRegister(None)
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        if it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME()) == name:
            return it.GetCurrentDataObject()
        it.GoToNextItem()
    sys.exit("airAtOrifice.py: no block " + name)


def face_flows(poly, cd):
    """Superficial gas volume flows (out, in) [m^3/s] through the faces of
    poly along their normals; cd holds U and alpha per face"""
    size = vtk.vtkCellSizeFilter()
    size.SetInputData(poly)
    size.ComputeAreaOn()
    size.Update()
    cn = vtk.vtkPolyDataNormals()
    cn.SetInputData(poly)
    cn.ComputeCellNormalsOn()
    cn.ComputePointNormalsOff()
    cn.SplittingOff()
    cn.ConsistencyOff()
    cn.AutoOrientNormalsOff()
    cn.Update()
    area = vtk_to_numpy(size.GetOutput().GetCellData().GetArray("Area"))
    normal = vtk_to_numpy(cn.GetOutput().GetCellData().GetNormals())
    U = vtk_to_numpy(cd.GetArray("U"))
    alpha = vtk_to_numpy(cd.GetArray("alpha"))
    q = alpha*np.einsum("ij,ij->i", U, normal)*area
    return q[q > 0].sum(), -q[q < 0].sum()


def patch_flows(ds):
    """Superficial gas volume flows (out, in) through a patch [m^3/s]"""
    geo = vtk.vtkGeometryFilter()
    geo.SetInputData(ds)
    geo.Update()
    return face_flows(geo.GetOutput(), geo.GetOutput().GetCellData())


def section_flows(mesh, z):
    """Superficial gas volume flows (up, down) [m^3/s] through the plane at
    height z: the cut polygons carry their cells' values"""
    plane = vtk.vtkPlane()
    plane.SetOrigin(0, 0, z)
    plane.SetNormal(0, 0, 1)
    cut = vtk.vtkCutter()
    cut.SetInputData(mesh)
    cut.SetCutFunction(plane)
    cut.GenerateTrianglesOff()
    cut.Update()
    poly = cut.GetOutput()
    if poly.GetNumberOfCells() == 0:
        sys.exit("airAtOrifice.py: the plane z = %g cuts no cell" % z)
    # Orient every polygon's normal along +z
    n = vtk.vtkPolyDataNormals()
    n.SetInputData(poly)
    n.ComputeCellNormalsOn()
    n.ComputePointNormalsOff()
    n.SplittingOff()
    n.ConsistencyOff()
    n.AutoOrientNormalsOff()
    n.Update()
    nz = vtk_to_numpy(n.GetOutput().GetCellData().GetNormals())[:, 2]
    U = vtk_to_numpy(poly.GetCellData().GetArray("U"))
    alpha = vtk_to_numpy(poly.GetCellData().GetArray("alpha"))
    size = vtk.vtkCellSizeFilter()
    size.SetInputData(poly)
    size.ComputeAreaOn()
    size.Update()
    area = vtk_to_numpy(size.GetOutput().GetCellData().GetArray("Area"))
    q = alpha*U[:, 2]*area*np.abs(nz)
    return q[q > 0].sum(), -q[q < 0].sum()


def bead_velocity(case, times, z, rTube):
    """The beads' mean vertical velocity [m/s] within 0.5 mm of height z
    and within rTube of the axis, over the cloud's writes at times; None if
    the cloud was not written"""
    pvd = os.path.join(case, "VTK", "demCloud.pvd")
    if not os.path.isfile(pvd):
        return None
    files = {}
    for ds in ET.parse(pvd).getroot().iter("DataSet"):
        files[round(float(ds.get("timestep")), 6)] = ds.get("file")
    uz = []
    for t in times:
        f = files.get(round(float(t), 6))
        if f is None:
            continue
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(case, "VTK", f))
        r.Update()
        out = r.GetOutput()
        if out.GetNumberOfPoints() == 0:
            continue
        X = vtk_to_numpy(out.GetPoints().GetData())
        U = vtk_to_numpy(out.GetPointData().GetArray("U"))
        m = (np.abs(X[:, 2] - z) < 0.0005) & (np.hypot(X[:, 0], X[:, 1])
                                               < rTube)
        if m.any():
            uz.append(U[m, 2].mean())
    return np.mean(uz) if uz else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--tMin", type=float, default=None,
                    help="first write time (default: half the last one)")
    ap.add_argument("--tMax", type=float, default=1e30)
    ap.add_argument("--rhoGas", type=float, default=1.2)
    ap.add_argument("--rhoSolid", type=float, default=2500.0)
    ap.add_argument("--zOrifice", type=float, default=0.002)
    ap.add_argument("--rOrifice", type=float, default=0.0025)
    ap.add_argument("--zTube", type=float, default=0.0015,
                    help="height of the tube's cross-section [m]")
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--zTop", type=float, default=0.102)
    a = ap.parse_args()

    foams = sorted(glob.glob(os.path.join(a.case, "*.foam")))
    foam = foams[0] if foams else os.path.join(a.case, "case.foam")
    open(foam, "a").close()
    r = vtk.vtkOpenFOAMReader()
    r.SetFileName(foam)
    r.SetCreateCellToPoint(0)
    r.UpdateInformation()
    r.SetPatchArrayStatus("internalMesh", 1)
    r.SetPatchArrayStatus("patch/top", 1)
    r.SetPatchArrayStatus("patch/outlet", 1)
    allTimes = vtk_to_numpy(r.GetTimeValues())
    if a.tMin is None:
        a.tMin = 0.5*allTimes.max() if len(allTimes) else 0
    times = [t for t in allTimes if a.tMin - 1e-9 <= t <= a.tMax and t > 0]
    if not times:
        sys.exit("airAtOrifice.py: no write time in [tMin, tMax]")

    r.UpdateTimeStep(times[0])
    r.Update()
    zLow = max(-0.01, block(r.GetOutput(), "internalMesh").GetBounds()[4])
    zBins = np.arange(np.floor(1e3*zLow + 1e-6)*1e-3, 0.03 + 1e-9, 0.001)
    pSum = np.zeros(len(zBins) - 1)
    aSum = np.zeros_like(pSum)
    uSum = np.zeros_like(pSum)
    flows = []
    for t in times:
        r.UpdateTimeStep(t)
        r.Update()
        mb = r.GetOutput()
        mesh = block(mb, "internalMesh")
        cc = vtk.vtkCellCenters()
        cc.SetInputData(mesh)
        cc.Update()
        X = vtk_to_numpy(cc.GetOutput().GetPoints().GetData())
        cd = mesh.GetCellData()
        p = vtk_to_numpy(cd.GetArray("p"))
        alpha = vtk_to_numpy(cd.GetArray("alpha"))
        U = vtk_to_numpy(cd.GetArray("U"))
        pDyn = a.rhoGas*(p - a.g*(a.zTop - X[:, 2]))
        col = np.hypot(X[:, 0], X[:, 1]) < a.rOrifice
        k = np.digitize(X[:, 2], zBins) - 1
        for b in range(len(pSum)):
            m = col & (k == b)
            pSum[b] += pDyn[m].mean() if m.any() else np.nan
            aSum[b] += alpha[m].mean() if m.any() else np.nan
            uSum[b] += U[m, 2].mean() if m.any() else np.nan
        flows.append(patch_flows(block(mb, "top"))
                     + patch_flows(block(mb, "outlet"))
                     + section_flows(mesh, a.zTube))
    nT = len(times)
    zc = 0.5*(zBins[1:] + zBins[:-1])
    pM, aM, uM = pSum/nT, aSum/nT, uSum/nT
    # Columns: top out, top in, outlet out, outlet in, tube up, tube down
    q = np.array(flows).mean(axis=0)

    # The gradient across the orifice: the column's bins within 1 mm of it
    below = (zc < a.zOrifice) & (zc > a.zOrifice - 0.001)
    above = (zc > a.zOrifice) & (zc < a.zOrifice + 0.001)
    dPdz = (pM[above].mean() - pM[below].mean())/(zc[above].mean()
                                                  - zc[below].mean())
    alphaO = 0.5*(aM[above].mean() + aM[below].mean())
    rhoB = a.rhoSolid*(1 - alphaO)
    corr = (np.sqrt(max(0.0, 1 + dPdz/(rhoB*a.g))) if rhoB > 0
            else float("nan"))
    iMin = np.nanargmin(pM)
    # The gas in the tube: the column's bin at zTube
    kTube = np.argmin(np.abs(zc - a.zTube))
    uBeads = bead_velocity(a.case, times, zc[kTube], a.rOrifice)

    lines = [
        "airAtOrifice: %d write times in [%.3f, %.3f] s" % (nT, times[0],
                                                           times[-1]),
        "gas through top (the rim), superficial: in %.3e m^3/s, out %.3e "
        "m^3/s" % (q[1], q[0]),
        "gas through outlet: in %.3e m^3/s, out %.3e m^3/s" % (q[3], q[2]),
        "gas through the tube (z = %.1f mm): up %.3e m^3/s, down %.3e m^3/s"
        % (1e3*a.zTube, q[4], q[5]),
        "pressure minimum on the orifice column: %.3f Pa at z = %.1f mm"
        % (pM[iMin], 1e3*zc[iMin]),
        "dP/dz across the orifice (z = %.1f mm): %.1f Pa/m, alpha %.3f, "
        "rho_b g %.0f Pa/m" % (1e3*a.zOrifice, dPdz, alphaO, rhoB*a.g),
        "hydrodynamic correction sqrt(1 + dP/dz/(rho_b g)) = %.4f" % corr,
    ]
    if uBeads is not None:
        lines.append("in the tube (z = %.1f mm): beads' U_z %.3f m/s, gas U_z "
                     "%.3f m/s (alpha %.3f), slip %.3f m/s"
                     % (1e3*zc[kTube], uBeads, uM[kTube], aM[kTube],
                        uM[kTube] - uBeads))
    out = "\n".join(lines) + "\n"
    print(out, end="")
    open(os.path.join(a.case, "airAtOrifice_summary.txt"), "w").write(out)

    np.savetxt(os.path.join(a.case, "airAtOrifice_column.txt"),
               np.column_stack((1e3*zc, pM, aM, uM))[np.isfinite(pM)],
               fmt="%.5g",
               header="orifice column (r < %g m), mean of %d writes in "
               "%.3f-%.3f s\nz [mm]  p - p_hydrostatic [Pa]  alpha  gas U_z "
               "[m/s]" % (a.rOrifice, nT, times[0], times[-1]))
    fig, ax = plt.subplots(1, 3, figsize=(12, 4.2), sharey=True)
    zmm = 1e3*zc
    ok = np.isfinite(pM)
    pM, aM, uM, zmm = pM[ok], aM[ok], uM[ok], zmm[ok]
    ax[0].plot(pM, zmm, "o-")
    ax[0].set_xlabel("p - p_hydrostatic [Pa]")
    ax[0].set_ylabel("z [mm]")
    ax[1].plot(aM, zmm, "o-")
    ax[1].set_xlabel("alpha (gas)")
    ax[2].plot(uM, zmm, "o-")
    ax[2].set_xlabel("gas U_z [m/s]")
    for x in ax:
        x.axhline(1e3*a.zOrifice, color="k", lw=0.8, ls="--")
        x.grid(alpha=0.3)
    ax[0].text(0.02, 0.97, "orifice (dashed)", transform=ax[0].transAxes,
               va="top")
    fig.suptitle("Orifice column (r < %.1f mm), mean of %d writes in "
                 "%.2f-%.2f s" % (1e3*a.rOrifice, nT, times[0], times[-1]))
    fig.tight_layout()
    fig.savefig(os.path.join(a.case, "airAtOrifice.png"), dpi=110)


if __name__ == "__main__":
    main()
