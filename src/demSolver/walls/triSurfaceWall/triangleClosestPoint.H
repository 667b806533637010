/*---------------------------------------------------------------------------*\
Description
    Closest point of a triangle to a point, with the feature it lies on
    (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5).
    Feature: 0 face, 1 edge ab, 2 edge bc, 3 edge ca, 4 a, 5 b, 6 c.
\*---------------------------------------------------------------------------*/
#ifndef dem_triangleClosestPoint_H
#define dem_triangleClosestPoint_H

#include "vector.H"

namespace Foam
{
namespace dem
{

inline point triangleClosestPoint
(
    const point& p,
    const point& a,
    const point& b,
    const point& c,
    label& feature
)
{
    const vector ab = b - a, ac = c - a, ap = p - a;
    const scalar d1 = ab & ap, d2 = ac & ap;
    if (d1 <= 0 && d2 <= 0) { feature = 4; return a; }

    const vector bp = p - b;
    const scalar d3 = ab & bp, d4 = ac & bp;
    if (d3 >= 0 && d4 <= d3) { feature = 5; return b; }

    const scalar vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        feature = 1;
        return a + (d1/(d1 - d3))*ab;
    }

    const vector cp = p - c;
    const scalar d5 = ab & cp, d6 = ac & cp;
    if (d6 >= 0 && d5 <= d6) { feature = 6; return c; }

    const scalar vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        feature = 3;
        return a + (d2/(d2 - d6))*ac;
    }

    const scalar va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        feature = 2;
        return b + ((d4 - d3)/((d4 - d3) + (d5 - d6)))*(c - b);
    }

    feature = 0;
    const scalar denom = 1/(va + vb + vc);
    return a + ab*(vb*denom) + ac*(vc*denom);
}

} // End namespace dem
} // End namespace Foam

#endif
