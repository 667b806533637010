#!/usr/bin/python3
"""voidFraction: the 'divided' void fraction and the gas of a packed bed on
two processors cut through the bed equal the serial run's: the gas volume
fraction alpha of every cell within 1e-9 (a satellite point's share that
falls in the other processor's cells reaches them), and the solid volume
sum(1 - alpha) V equals the beads' volume (4000 pi d^3/6) to 1e-9.

usage: check.py workDir          exit status 1 on failure
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "coupled"))
from foamFields import latestTime, readField  # noqa: E402

work = os.path.abspath(sys.argv[1])
fields = {}
for name in ("np1", "np2"):
    case = os.path.join(work, name)
    t = latestTime(case)
    fields[name] = (t, readField(os.path.join(case, t, "alpha")))
(t1, a1), (t2, a2) = fields["np1"], fields["np2"]
if t1 != t2 or len(a1) != len(a2):
    print("check.py: FAILED: times %s %s, %d and %d cells" % (t1, t2, len(a1), len(a2)))
    sys.exit(1)
dev = max(abs(x - y) for x, y in zip(a1, a2))
# 2 x 2 x 30 cells of 6 x 6 x 3 mm
V = 0.006*0.006*0.003
solid = sum(1 - a for a in a2)*V
beads = 4000*math.pi*1e-3**3/6
print("check.py: t = %s: alpha on 2 processors vs serial: largest difference "
      "%.2e; solid volume %.12e m^3, beads %.12e m^3 (relative %.1e)"
      % (t1, dev, solid, beads, abs(solid - beads)/beads))
if dev > 1e-9 or abs(solid - beads) > 1e-9*beads:
    print("check.py: FAILED")
    sys.exit(1)
print("check.py: passed")
