#!/usr/bin/python3
"""Write a horizontal annulus as an ASCII STL surface (the plenum's roof).

The annulus lies at height z, from radius r0 (the hopper's outlet tube,
with the tube's nSegments so that the two surfaces share their ring) out
to radius r1 (beyond the background box, so that it cuts the box). Lengths
in metres.

usage: makePlateStl.py z r0 r1 out.stl [nSegments]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "common"))
from makeHopperStl import ring, band, writeStl  # noqa: E402


def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__)
    z, r0, r1 = (float(a) for a in argv[1:4])
    out = argv[4]
    n = int(argv[5]) if len(argv) > 5 else 64
    if not (r1 > r0 > 0 and n >= 3):
        sys.exit("makePlateStl.py: need r1 > r0 > 0, nSegments >= 3")
    tris = band(ring(r0, z, n), ring(r1, z, n))
    writeStl(out, "plate", tris)
    print("makePlateStl.py: %d triangles, z %g m, r %g-%g m -> %s"
          % (len(tris), z, r0, r1, out))


if __name__ == "__main__":
    main(sys.argv)
