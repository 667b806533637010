#!/usr/bin/python3
"""Write a hopper as an ASCII STL surface (open at the top and the bottom).

From the bottom up: an outlet tube of diameter D0 and length Lt from
z = 0, a cone from D0 to D over height Hc, a cylinder of diameter D and
height H. Lengths in metres. The same file serves the DEM walls and, if
wanted, snappyHexMesh.

usage: makeHopperStl.py D H Hc D0 Lt out.stl [nSegments]
"""
import math
import sys


def ring(r, z, n):
    return [(r*math.cos(2*math.pi*k/n), r*math.sin(2*math.pi*k/n), z)
            for k in range(n)]


def band(lower, upper):
    """Triangles between two rings, normals facing the axis (inside)."""
    n = len(lower)
    tris = []
    for k in range(n):
        a, b = lower[k], lower[(k + 1) % n]
        c, d = upper[k], upper[(k + 1) % n]
        tris.append((a, c, b))
        tris.append((b, c, d))
    return tris


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz = bx - ax, by - ay, bz - az
    vx, vy, vz = cx - ax, cy - ay, cz - az
    nx, ny, nz = uy*vz - uz*vy, uz*vx - ux*vz, ux*vy - uy*vx
    m = math.sqrt(nx*nx + ny*ny + nz*nz) or 1.0
    return nx/m, ny/m, nz/m


def writeStl(out, name, tris):
    """Write the triangles as the ASCII STL solid name in file out."""
    with open(out, "w") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            f.write(" facet normal %g %g %g\n  outer loop\n" % normal(t))
            for v in t:
                f.write("   vertex %.9g %.9g %.9g\n" % v)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid %s\n" % name)


def main(argv):
    if len(argv) < 7:
        sys.exit(__doc__)
    D, H, Hc, D0, Lt = (float(a) for a in argv[1:6])
    out = argv[6]
    n = int(argv[7]) if len(argv) > 7 else 64
    if not (D > D0 > 0 and H > 0 and Hc > 0 and Lt >= 0):
        sys.exit("makeHopperStl.py: need D > D0 > 0, H > 0, Hc > 0, Lt >= 0")
    z1, z2, z3 = Lt, Lt + Hc, Lt + Hc + H
    rings = [ring(D0/2, 0.0, n)] if Lt > 0 else []
    rings += [ring(D0/2, z1, n), ring(D/2, z2, n), ring(D/2, z3, n)]
    tris = []
    for lo, up in zip(rings[:-1], rings[1:]):
        tris += band(lo, up)
    writeStl(out, "hopper", tris)
    print("makeHopperStl.py: %d triangles, height %g m -> %s"
          % (len(tris), z3, out))


if __name__ == "__main__":
    main(sys.argv)
