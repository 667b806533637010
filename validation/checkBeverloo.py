#!/usr/bin/python3
"""Beverloo check of hopperMonodisperse -frictional.

Reads <case>/discharge_summary.json (written by plotDischarge.py): the
steady rate and Beverloo's rate with the measured bulk density. Passes if
the simulated rate is within 30 % of Beverloo's. Writes <case>/beverloo.txt.

usage: checkBeverloo.py caseDir        exit status 1 on failure
"""
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    case = sys.argv[1]
    with open(os.path.join(case, "discharge_summary.json")) as f:
        s = json.load(f)
    if "ratio" not in s:
        print("checkBeverloo.py: FAILED: no steady rate or bulk density "
              "(discharge incomplete?)")
        sys.exit(1)
    ok = abs(s["ratio"] - 1) <= 0.3
    msg = ("simulated %.4g kg/s, Beverloo %.4g kg/s (rho_b %.1f kg/m3), "
           "ratio %.3f: %s" % (s["rate"], s["beverloo"], s["bulkDensity"],
                               s["ratio"], "within 30 %" if ok else
                               "NOT within 30 %"))
    with open(os.path.join(case, "beverloo.txt"), "w") as f:
        f.write(msg + "\n")
    print("checkBeverloo.py: " + msg + "; plot "
          + os.path.abspath(os.path.join(case, "discharge.png")))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
