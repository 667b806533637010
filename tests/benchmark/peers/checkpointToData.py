#!/usr/bin/python3
"""Write the particles of a dpmFoam checkpoint (demBench's cached beds) as a
LIGGGHTS data file for atom_style granular (type 1, walls type 2): positions,
diameters, densities, velocities and angular velocities, so that LIGGGHTS
times the same bed as demBench -packing.

    checkpointToData.py bed.h5 bed.data [density] [xlo xhi ylo yhi zlo zhi]
"""
import sys
import h5py
import numpy as np


def main(argv):
    if len(argv) not in (3, 4, 10):
        sys.exit(__doc__)
    rho = float(argv[3]) if len(argv) > 3 else 2500.0
    box = [float(a) for a in argv[4:10]] or [-0.031, 0.031, -0.031, 0.031, -0.02, 0.104]
    with h5py.File(argv[1], "r") as f:
        x = f["particles/x"][:]
        U = f["particles/U"][:]
        w = f["particles/omega"][:]
        d = f["particles/d"][:]
    n = len(d)
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    if np.any(x < lo) or np.any(x > hi):
        sys.exit("checkpointToData.py: particle centres outside the box %s" % box)
    with open(argv[2], "w") as o:
        o.write("LIGGGHTS data file from %s\n\n%d atoms\n2 atom types\n\n" % (argv[1], n))
        for a, b, ax in zip(lo, hi, "xyz"):
            o.write("%.9g %.9g %slo %shi\n" % (a, b, ax, ax))
        o.write("\nAtoms\n\n")
        for i in range(n):
            o.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % ((i + 1, d[i], rho) + tuple(x[i])))
        o.write("\nVelocities\n\n")
        for i in range(n):
            o.write("%d %.17g %.17g %.17g %.17g %.17g %.17g\n" % ((i + 1,) + tuple(U[i]) + tuple(w[i])))
    print("checkpointToData.py: %d particles, d %.4g-%.4g m -> %s" % (n, d.min(), d.max(), argv[2]))


if __name__ == "__main__":
    main(sys.argv)
