#!/usr/bin/python3
"""settlingBed: the same bed on 1, 2, 3 (scotch) and 4 processors and
across processor counts.

- positions and velocities of every particle (matched by id) after the
  same DEM steps equal the serial run's: |dx| / d_min <= 1e-9 and
  |dU| <= 1e-9 (|U|max + 1 mm/s); the same set of ids, the same diameters;
- the parallel runs migrated particles (their logs report it);
- the 2-processor run reconstructed with reconstructPar has every particle
  once (ids, read by vtkPOpenFOAMReader, ParaView's reader), as has the
  decomposed case;
- decomposed by particles (decomposePar's weightField particleCount of
  the pour) a cut across the height balances the particles within 10 %,
  where the cut by cells leaves 40 % more than the mean on one processor;
- the last VTK write of the 2-processor run is one .pvtp whose pieces
  hold every particle once;
- the mass ledger: inserted = in domain (no outlet), on every run;
- the pour's checkpoint restarted and written again with no step between
  (checkpointBench) on 1, 2 and 4 processors: the three files hold the
  same particles (by id, every field bitwise equal to the pour's) and
  contact histories, and every dataset has the same checksum attribute
  on 1, 2 and 4 processors; tools/python/demCheckpoint.py verifies every
  file written in parallel.

usage: check.py workDir          exit status 1 on failure
"""
import glob
import os
import re
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "tools", "python"))
import demCheckpoint  # noqa: E402
import vtk
from vtk.util.numpy_support import vtk_to_numpy

TOL = 1e-9


def fail(msg):
    print("check.py: FAILED: " + msg)
    sys.exit(1)


def final_state(case):
    files = glob.glob(os.path.join(case, "checkpoints", "demState_*.h5"))
    if not files:
        fail("no checkpoint in " + case)
    best = None
    for f in files:
        with h5py.File(f, "r") as h:
            t = float(h.attrs["runTime"])
            if best is None or t > best[0]:
                best = (t, f)
    with h5py.File(best[1], "r") as h:
        p = h["particles"]
        ids = p["id"][...]
        order = np.argsort(ids)
        led = h["ledger"]
        return {
            "t": best[0], "id": ids[order], "x": p["x"][...][order],
            "U": p["U"][...][order], "d": p["d"][...][order],
            "nInserted": led["nInserted"][...],
            "nRemoved": led["nRemoved"][...],
            "step": int(h.attrs["step"]),
        }


def checksums(f):
    """Every dataset's checksum attribute, by path."""
    out = {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset):
            out[name] = int(obj.attrs["checksum"])
    with h5py.File(f, "r") as h:
        h.visititems(visit)
    return out


def rows_by_key(f):
    """Particles (every restart field) by id and contact histories by
    key, as sorted arrays."""
    with h5py.File(f, "r") as h:
        p = h["particles"]
        order = np.argsort(p["id"][...])
        parts = {k: p[k][...][order] for k in p}
        pair = h["contacts/pair"]
        pid = pair["id"][...]
        po = np.lexsort((pid[:, 1], pid[:, 0]))
        wall = h["contacts/wall"]
        wid = wall["id"][...]
        wo = np.lexsort((wall["feature"][...], wall["wall"][...], wid))
        return (parts, {"id": pid[po], "xi": pair["xi"][...][po]},
                {k: wall[k][...][wo] for k in wall})


def check_same_state(work):
    """The pour's checkpoint rewritten on 1, 2 and 4 processors."""
    orig = os.path.join(work, "pour", "checkpoints", "demState_0.04.h5")
    ref_rows = rows_by_key(orig)
    sums = {}
    for n in (1, 2, 4):
        f = os.path.join(work, "same%d" % n, "checkpoints", "demState_0.04.h5")
        demCheckpoint.load(f)      # raises unless every checksum verifies
        rows = rows_by_key(f)
        for group, a, b in zip(("particles", "pair", "wall"), ref_rows, rows):
            if sorted(a) != sorted(b):
                fail("same%d: %s fields %s, the pour's %s"
                     % (n, group, sorted(b), sorted(a)))
            for k in a:
                if a[k].shape != b[k].shape or \
                   a[k].tobytes() != b[k].tobytes():
                    fail("same%d: %s/%s differs from the pour's checkpoint"
                         % (n, group, k))
        sums[n] = checksums(f)
        with h5py.File(f, "r") as h:
            print("check.py: same%d: %d particles, %d pair and %d wall "
                  "histories, bitwise the pour's (by id)"
                  % (n, h.attrs["nParticles"], len(h["contacts/pair/xi"]),
                     len(h["contacts/wall/xi"])))
    if len(ref_rows[1]["xi"]) == 0 or len(ref_rows[2]["xi"]) == 0:
        fail("the pour's checkpoint has no pair or no wall histories")
    for n in (2, 4):
        diff = [k for k in sums[1] if sums[n].get(k) != sums[1][k]]
        if diff or sorted(sums[n]) != sorted(sums[1]):
            fail("same%d: checksum attributes differ from the serial "
                 "write's: %s" % (n, diff or "other datasets"))
    print("check.py: same state written on 1, 2 and 4 processors: the same "
          "%d checksum attributes" % len(sums[1]))
    for name in ("np2", "np3", "np4", "np2to1"):
        for f in glob.glob(os.path.join(work, name, "checkpoints", "*.h5")):
            demCheckpoint.load(f)
    print("check.py: demCheckpoint.py verifies every checkpoint written "
          "in parallel")


def migrated(log):
    n = 0
    with open(log) as f:
        for line in f:
            m = re.search(r"migrated (\d+)", line)
            if m:
                n += int(m.group(1))
    return n


def read_cloud(case, decomposed):
    foam = os.path.join(case, "check.foam")
    open(foam, "w").close()
    # ParaView's reader of decomposed and reconstructed cases
    r = vtk.vtkPOpenFOAMReader()
    controller = vtk.vtkDummyController()
    r.SetController(controller)
    r.SetFileName(foam)
    r.SetCaseType(0 if decomposed else 1)
    r.UpdateInformation()
    r.EnableAllLagrangianArrays()
    times = r.GetTimeValues()
    t = times.GetValue(times.GetNumberOfTuples() - 1)
    r.GetOutputInformation(0).Set(
        vtk.vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP(), t)
    r.Update()
    ids = []
    it = r.GetOutput().NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())
        obj = it.GetCurrentDataObject()
        if name == "demCloud" and obj.GetPointData().GetArray("id"):
            ids.append(vtk_to_numpy(obj.GetPointData().GetArray("id")))
        it.GoToNextItem()
    os.remove(foam)
    if not ids:
        fail("vtkPOpenFOAMReader found no cloud in %s (%s)"
             % (case, "decomposed" if decomposed else "reconstructed"))
    return np.concatenate(ids)


def main():
    work = os.path.abspath(sys.argv[1])
    ref = final_state(os.path.join(work, "np1"))
    dmin = ref["d"].min()
    umax = np.abs(ref["U"]).max()
    print("check.py: serial reference: %d particles, DEM step %d, t = %g s, "
          "|U|max %.3g m/s" % (len(ref["id"]), ref["step"], ref["t"], umax))
    if ref["nInserted"].sum() != len(ref["id"]) + ref["nRemoved"].sum():
        fail("serial ledger out of balance")
    for name in ("np2", "np3", "np4", "np2to1", "np1to4", "np2byParticles"):
        s = final_state(os.path.join(work, name))
        if s["step"] != ref["step"] or not np.array_equal(s["id"], ref["id"]):
            fail("%s: DEM step %d, %d ids; serial: step %d, %d ids"
                 % (name, s["step"], len(s["id"]), ref["step"], len(ref["id"])))
        if not np.array_equal(s["d"], ref["d"]):
            fail(name + ": diameters differ from the serial run's")
        if not np.array_equal(s["nInserted"], ref["nInserted"]) \
           or not np.array_equal(s["nRemoved"], ref["nRemoved"]):
            fail(name + ": ledger differs from the serial run's")
        dx = np.abs(s["x"] - ref["x"]).max()/dmin
        du = np.abs(s["U"] - ref["U"]).max()/(umax + 1e-3)
        print("check.py: %-7s max |dx|/d_min %.2e, max |dU|/(|U|max + 1 mm/s)"
              " %.2e" % (name, dx, du))
        if dx > TOL or du > TOL:
            fail("%s differs from the serial run by more than %g" % (name, TOL))
    for name in ("np2", "np3", "np4"):
        n = migrated(os.path.join(work, name, "log.dpmHopperFoam"))
        print("check.py: %s: %d particles migrated" % (name, n))
        if n <= 0:
            fail(name + ": no particle migrated (the test needs migration)")
    imb = {}
    for name in ("np2byCells", "np2byParticles"):
        log = open(os.path.join(work, name, "log.dpmHopperFoam")).read()
        imb[name] = float(re.findall(r"imbalance max/mean ([0-9.eE+-]+)",
                                     log)[-1])
    print("check.py: cut across the height: particle imbalance (max/mean) "
          "%.3f by cells, %.3f with weightField particleCount"
          % (imb["np2byCells"], imb["np2byParticles"]))
    if imb["np2byParticles"] > 1.1 or imb["np2byCells"] < 1.3:
        fail("balancing by particleCount: imbalance %.3f (by cells %.3f)"
             % (imb["np2byParticles"], imb["np2byCells"]))
    for decomposed in (True, False):
        ids = np.sort(read_cloud(os.path.join(work, "np2"), decomposed))
        kind = "decomposed" if decomposed else "reconstructed"
        if not np.array_equal(ids, ref["id"]):
            fail("np2 %s cloud: %d particles, %d unique; expected %d"
                 % (kind, len(ids), len(np.unique(ids)), len(ref["id"])))
        print("check.py: np2 %s cloud read by vtkPOpenFOAMReader: every "
              "particle once (%d)" % (kind, len(ids)))
    pvd = os.path.join(work, "np2", "VTK", "demCloud.pvd")
    last = open(pvd).read().split('file="')[-1].split('"')[0]
    if not last.endswith(".pvtp"):
        fail(pvd + ": the parallel write is not a .pvtp: " + last)
    r = vtk.vtkXMLPPolyDataReader()
    r.SetFileName(os.path.join(work, "np2", "VTK", last))
    r.Update()
    ids = np.sort(vtk_to_numpy(r.GetOutput().GetPointData().GetArray("id")))
    if not np.array_equal(ids, ref["id"]):
        fail("%s: %d particles, expected %d" % (last, len(ids), len(ref["id"])))
    print("check.py: np2 %s (one piece per processor) read by "
          "vtkXMLPPolyDataReader: every particle once" % last)
    check_same_state(work)
    print("check.py: passed")


if __name__ == "__main__":
    main()
