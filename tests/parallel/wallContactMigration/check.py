#!/usr/bin/python3
"""wallContactMigration: beads that migrate while they touch a wall.

Beads resting on the floor slide across the processors' cut; a checkpoint
at every fluid step migrates those that crossed since the last list build
outside a DEM step. The domain guard must not take such a bead for a new
placement overlapping the floor (before the fix the run stopped at
t = 0.035 s with "was placed at ... overlapping wall floor").

- the run ended (no FatalError) and wrote a checkpoint at every fluid step;
- the processors' log lines report particles migrated;
- the last checkpoint holds the 60 beads once (ids), all in the domain,
  and beads on processor 1's side of the cut (x > 0) touching the floor.

usage: check.py workDir          exit status 1 on failure
"""
import glob
import os
import re
import sys

import h5py

run = os.path.join(sys.argv[1], "np2")
log = open(os.path.join(run, "log.dpmHopperFoam")).read()
bad = []


def check(ok, msg):
    print("wallContactMigration: %s: %s" % (msg, "ok" if ok else "FAILED"))
    ok or bad.append(msg)


check("FATAL" not in log and re.search(r"^End\b", log, re.M) is not None,
      "the run ended without an error")
nWrites = len(re.findall(r"^Wrote checkpoint ", log, re.M))
check(nWrites >= 290, "%d checkpoints written (one per fluid step, >= 290)"
      % nWrites)
migrated = [int(m) for m in re.findall(r"processors 2: .* migrated (\d+),", log)]
check(sum(migrated) > 0, "particles migrated: %d" % sum(migrated))
last = sorted(glob.glob(os.path.join(run, "checkpoints", "demState_*.h5")),
              key=lambda f: float(f.rsplit("_", 1)[1][:-3]))[-1]
with h5py.File(last, "r") as h:
    p = h["particles"]
    ids, x, d = p["id"][...], p["x"][...], p["d"][...]
check(len(ids) == 60 and len(set(ids.tolist())) == 60,
      "%s: %d beads, %d ids" % (os.path.basename(last), len(ids),
                                len(set(ids.tolist()))))
inside = ((x[:, 0] > -0.01) & (x[:, 0] < 0.009) & (abs(x[:, 1]) < 0.004)
          & (x[:, 2] > 0.001))
check(inside.all(), "every bead in the domain")
touching = (x[:, 0] > 0) & (x[:, 2] - 0.5*d < 0.001)
check(touching.sum() > 0, "%d beads beyond the cut touching the floor"
      % touching.sum())
sys.exit(1 if bad else 0)
