/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dpmFoam: CFD-DEM on OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dpmFoam, built on OpenFOAM (GPL v3 or later).
Class
    Foam::psdTable

Description
    Piecewise-linear cumulative distribution of particle diameter.

    Nodes \f$(d_i, F_i)\f$, \f$i = 0 \dots N-1\f$, with \f$d_i\f$ strictly
    ascending [m], \f$F_0 = 0\f$, \f$F_{N-1} = 1\f$ and \f$F_i\f$
    nondecreasing. Between nodes the CDF is linear, i.e. the density is
    constant on each interval:

    \f[
        f(d) = \frac{F_{i+1} - F_i}{d_{i+1} - d_i},
        \qquad d_i \le d < d_{i+1}
    \f]

    Sampling is by inverse transform: for \f$u \in (0,1)\f$ find the
    interval with \f$F_i < u \le F_{i+1}\f$ by bisection and interpolate
    linearly. The moments are integrated exactly for the piecewise-constant
    density. Any number of nodes (at least two) is allowed.

    The checks of user data are done by the callers, which know the file
    and keyword; the constructor only asserts the invariants.

SourceFiles
    psdTable.C

\*---------------------------------------------------------------------------*/

#ifndef psdTable_H
#define psdTable_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class psdTable Declaration
\*---------------------------------------------------------------------------*/

class psdTable
{
    // Private data

        //- Diameters of the nodes [m], strictly ascending
        scalarList d_;

        //- Normalised CDF at the nodes []
        scalarList F_;


public:

    // Constructors

        //- Construct from nodes; F is normalised by its last value
        psdTable(const scalarList& d, const scalarList& F);


    // Member Functions

        //- Diameters of the nodes [m]
        const scalarList& diameters() const
        {
            return d_;
        }

        //- Normalised CDF at the nodes []
        const scalarList& values() const
        {
            return F_;
        }

        //- CDF at diameter d (0 below the first node, 1 above the last)
        scalar cdf(const scalar d) const;

        //- Density at diameter d [1/m]
        scalar pdf(const scalar d) const;

        //- Diameter with CDF u, for u in (0, 1) [m]
        scalar inverse(const scalar u) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
