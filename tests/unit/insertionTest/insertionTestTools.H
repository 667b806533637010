// Shared helpers of the insertion, outlet and monitor tests
#ifndef insertionTestTools_H
#define insertionTestTools_H

#include "demTestTools.H"
#include "massLedger.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include <cstdlib>
#include <string>

namespace insTest
{
using namespace Foam;

//- Phases fines (uniform 1-1.5 mm) and coarse (fixed 3 mm), soft springs
//  so that the automatic step is large
inline std::string materials(const std::string& extra = "")
{
    const std::string c =
        " restitution 0.5; friction 0.3; kn 10; ";
    return
        "contactModel linearSpringDashpot; collisionTimeRatio 5;"
        "phases {"
        " fines { density 2500;" + c
      + "   sizeDistribution { type uniform; minDiameter 1e-3;"
        "   maxDiameter 1.5e-3; } }"
        " coarse { density 2500;" + c
      + "   sizeDistribution { type fixed; diameter 3e-3; } } }"
        "wallMaterials { steel {" + c + "} }" + extra;
}

inline scalar sphereMass(scalar rho, scalar d)
{
    return rho*constant::mathematical::pi*d*d*d/6;
}

//- Largest overlap over all pairs divided by the smaller diameter
inline scalar maxOverlapRatio(const dem::particleStore& p)
{
    scalar worst = 0;
    for (label i = 0; i < p.size(); ++i)
    {
        for (label j = i + 1; j < p.size(); ++j)
        {
            const scalar ov =
                0.5*(p.d()[i] + p.d()[j]) - mag(p.x()[i] - p.x()[j]);
            worst = max(worst, ov/min(p.d()[i], p.d()[j]));
        }
    }
    return worst;
}

//- Mass of phase ph in the store [kg]
inline scalar phaseMass(const dem::particleStore& p, label ph)
{
    scalar m = 0;
    for (label i = 0; i < p.size(); ++i)
    {
        if (p.phase()[i] == ph) m += p.m()[i];
    }
    return m;
}

//- A fresh temporary directory
inline fileName tempDir()
{
    char tmpl[] = "/tmp/insertionTestXXXXXX";
    const char* d = mkdtemp(tmpl);
    return fileName(d ? d : "/tmp");
}

//- Write an ASCII STL of the axis-aligned cube [lo, hi]^3 (outward normals)
inline void writeCubeStl(const fileName& file, scalar lo, scalar hi)
{
    const point c(vector::uniform(0.5*(lo + hi)));
    OFstream os(file);
    os << "solid cube" << nl;
    for (direction ax = 0; ax < 3; ++ax)
    {
        for (const scalar s : {lo, hi})
        {
            const direction a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
            point q[4];
            const scalar u[4] = {lo, hi, hi, lo}, v[4] = {lo, lo, hi, hi};
            for (int k = 0; k < 4; ++k)
            {
                q[k][ax] = s; q[k][a1] = u[k]; q[k][a2] = v[k];
            }
            const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (const auto& t : tris)
            {
                point a = q[t[0]], b = q[t[1]], e = q[t[2]];
                vector n = (b - a) ^ (e - a);
                if ((n & ((a + b + e)/3 - c)) < 0) { std::swap(b, e); n = -n; }
                n /= mag(n);
                os << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z()
                   << nl << "outer loop" << nl;
                for (const point& x : {a, b, e})
                {
                    os << "vertex " << x.x() << ' ' << x.y() << ' ' << x.z() << nl;
                }
                os << "endloop" << nl << "endfacet" << nl;
            }
        }
    }
    os << "endsolid cube" << nl;
}

} // End namespace insTest

#endif
