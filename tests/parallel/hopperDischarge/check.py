#!/usr/bin/python3
"""hopperDischarge: a hopper filled by mass inflow and discharged, on 1, 2
and 4 processors.

- insertion independent of the processor count: the same particles (ids
  and diameters, from the final checkpoint and the discharge events of its
  ledger) on every run;
- the ledger exact on every run: inserted = in domain + discharged + lost,
  counts per phase;
- the discharge curves (discharge.dat) within their statistical scatter:
  the times at which 25, 50 and 75 % of the mass has left differ from the
  serial run's by at most 10 % of the serial discharge time (opening to
  75 %), and all runs discharge at least 75 %;
- the logs report particles migrating, and the per-processor counts.

usage: check.py workDir          exit status 1 on failure
"""
import glob
import os
import re
import sys

import h5py
import numpy as np


def fail(msg):
    print("check.py: FAILED: " + msg)
    sys.exit(1)


def inserted(case):
    files = sorted(glob.glob(os.path.join(case, "checkpoints", "*.h5")))
    with h5py.File(files[-1], "r") as h:
        ids = np.concatenate([h["particles/id"][...],
                              h["ledger/events/id"][...]])
        d = np.concatenate([h["particles/d"][...], h["ledger/events/d"][...]])
        n_in = len(h["particles/id"])
        led = h["ledger"]
        n_ins = int(led["nInserted"][...].sum())
        n_rem = int(led["nRemoved"][...].sum())
        n_lost = int(led["nLost"][...].sum()) if "nLost" in led else 0
    order = np.argsort(ids)
    return ids[order], d[order], (n_ins, n_in, n_rem, n_lost)


def discharge_times(case, open_time=0.15):
    files = glob.glob(os.path.join(case, "postProcessing", "discharge", "*",
                                   "discharge.dat"))
    if len(files) != 1:
        fail("%s: %d discharge.dat files" % (case, len(files)))
    data = np.loadtxt(files[0], ndmin=2)
    t, total = data[:, 0], data[:, 2]
    m0 = total[-1] + data[-1, 3]
    out = []
    for f in (0.25, 0.5, 0.75):
        k = np.nonzero(total >= f*m0)[0]
        out.append(t[k[0]] - open_time if len(k) else np.nan)
    return np.array(out), total[-1]/m0


def main():
    work = os.path.abspath(sys.argv[1])
    ref_ids, ref_d, ref_led = inserted(os.path.join(work, "np1"))
    ref_t, ref_frac = discharge_times(os.path.join(work, "np1"))
    print("check.py: serial: %d inserted, ledger (inserted, in domain, "
          "discharged, lost) %s, 25/50/75 %% at %s s after opening"
          % (len(ref_ids), ref_led, np.round(ref_t, 4)))
    for name in ("np1", "np2", "np4"):
        case = os.path.join(work, name)
        ids, d, led = inserted(case)
        if led[0] != led[1] + led[2] + led[3]:
            fail("%s: ledger out of balance %s" % (name, led))
        if led[0] != ref_led[0] or not np.array_equal(ids, ref_ids) \
           or not np.array_equal(d, ref_d):
            fail("%s: inserted particles differ from the serial run's "
                 "(%d vs %d)" % (name, len(ids), len(ref_ids)))
        t, frac = discharge_times(case)
        if not (frac >= 0.75) or not np.isfinite(t).all():
            fail("%s: discharged only %.0f %%" % (name, 100*frac))
        dev = np.abs(t - ref_t).max()/ref_t[-1]
        print("check.py: %s: same %d particles (ids, diameters), ledger %s, "
              "25/50/75 %% at %s s (largest difference %.1f %% of the "
              "serial discharge time)"
              % (name, len(ids), led, np.round(t, 4), 100*dev))
        if dev > 0.10:
            fail(name + ": discharge curve off by more than 10 %")
        if name != "np1":
            log = open(os.path.join(case, "log.dpmHopperFoam")).read()
            mig = sum(int(m) for m in re.findall(r"migrated (\d+)", log))
            if mig <= 0 or "imbalance" not in log:
                fail(name + ": the log shows no migration or no counts")
            print("check.py: %s: %d migrations" % (name, mig))
    print("check.py: passed")


if __name__ == "__main__":
    main()
