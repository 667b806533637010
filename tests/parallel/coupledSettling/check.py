#!/usr/bin/python3
"""coupledSettling: the settling check of tests/coupled/settling (terminal
velocity within 1 %, momentum exchange balanced over all processors) on
the reconstructed two-processor run, and the beads crossed the processor
boundary (migrations in the log).

usage: check.py workDir          exit status 1 on failure
"""
import os
import re
import subprocess
import sys

work = os.path.abspath(sys.argv[1])
case = os.path.join(work, "case")
here = os.path.dirname(os.path.abspath(__file__))
coupled = os.path.join(here, "..", "..", "coupled")
migrated = 0
with open(os.path.join(case, "log.dpmHopperFoam")) as f:
    for line in f:
        m = re.search(r"migrated (\d+)", line)
        if m:
            migrated += int(m.group(1))
print("check.py: %d particles migrated" % migrated)
if migrated <= 0:
    print("check.py: FAILED: no particle crossed the processor boundary")
    sys.exit(1)
sys.exit(subprocess.call([sys.executable,
                          os.path.join(coupled, "settling", "check.py"),
                          case, coupled]))
