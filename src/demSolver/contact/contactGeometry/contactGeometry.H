/*---------------------------------------------------------------------------*\
Struct
    Foam::dem::contactGeometry

Description
    Geometry and kinematics of one contact, computed once and shared by the
    normal, tangential and rolling sub-models, for particle-particle and
    particle-wall contacts alike.

    n points from particle i to the other body; overlap delta > 0 [m];
    the contact point, the centre of the overlap region, lies
    armI = r_i - delta/2 from centre i along n (and armJ = r_j - delta/2
    from centre j along -n; for a wall armJ = 0). With one contact point
    for both bodies, the contact torques conserve angular momentum. vRel [m/s] is the velocity of i relative to the
    other body at the contact point, vn = vRel & n (> 0 approaching),
    vt its tangential part, omegaRel the relative angular velocity.
\*---------------------------------------------------------------------------*/
#ifndef dem_contactGeometry_H
#define dem_contactGeometry_H

#include "vector.H"

namespace Foam
{
namespace dem
{

struct contactGeometry
{
    scalar delta;
    vector n;
    scalar armI;
    scalar armJ;
    scalar vn;
    vector vt;
    vector omegaRel;
    scalar rEff;
    scalar mEff;

    //- Particle i with particle j, nij the unit normal from i to j and
    //- dist the centres' distance
    inline void setPair
    (
        const vector& Ui, const vector& wi, scalar ri, scalar mi,
        const vector& Uj, const vector& wj, scalar rj, scalar mj,
        const vector& nij, scalar dist
    )
    {
        n = nij;
        delta = ri + rj - dist;
        armI = ri - 0.5*delta;
        armJ = rj - 0.5*delta;
        const vector vRel = (Ui - Uj) + ((armI*wi + armJ*wj) ^ n);
        vn = vRel & n;
        vt = vRel - vn*n;
        omegaRel = wi - wj;
        rEff = ri*rj/(ri + rj);
        mEff = mi*mj/(mi + mj);
    }

    //- Particle i with a wall point p (moving with Uw) at distance dist
    inline void setWall
    (
        const vector& Ui, const vector& wi, scalar ri, scalar mi,
        const vector& Uw, const vector& niw, scalar dist
    )
    {
        n = niw;
        delta = ri - dist;
        armI = ri - 0.5*delta;
        armJ = 0;
        const vector vRel = (Ui - Uw) + ((armI*wi) ^ n);
        vn = vRel & n;
        vt = vRel - vn*n;
        omegaRel = wi;
        rEff = ri;
        mEff = mi;
    }
};

} // End namespace dem
} // End namespace Foam

#endif
