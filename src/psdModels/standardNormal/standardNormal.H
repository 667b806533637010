/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dpmFoam: CFD-DEM on OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dpmFoam, built on OpenFOAM (GPL v3 or later).
Namespace
    Foam::standardNormal

Description
    Functions of the standard normal distribution, used by the normal and
    logNormal particle size distributions:

    \f[
        \Phi(x) = \frac{1}{2} \mathrm{erfc}\left(-\frac{x}{\sqrt{2}}\right),
        \qquad
        Q(x) = 1 - \Phi(x) = \frac{1}{2}\mathrm{erfc}\left(\frac{x}{\sqrt{2}}\right)
    \f]

    The inverse \f$\Phi^{-1}\f$ is the rational approximation of Acklam
    (relative error 1.15e-9) refined by one Halley step to full double
    precision. Truncated sampling on \f$[\alpha, \beta]\f$ is by inverse
    transform, evaluated in the lower or upper tail (through \f$\Phi\f$ or
    \f$Q\f$) so that no precision is lost when the interval lies far in a
    tail.

SourceFiles
    standardNormal.C

\*---------------------------------------------------------------------------*/

#ifndef standardNormal_H
#define standardNormal_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace standardNormal
{

//- Cumulative distribution function Phi(x)
scalar Phi(const scalar x);

//- Upper tail Q(x) = 1 - Phi(x), accurate for large x
scalar Q(const scalar x);

//- Inverse of Phi for p in (0, 1)
scalar PhiInv(const scalar p);

//- Standard normal truncated to [alpha, beta] from u in (0, 1)
scalar sampleTruncated(const scalar alpha, const scalar beta, const scalar u);

//- CDF of the standard normal truncated to [alpha, beta], at x
scalar truncatedCdf(const scalar alpha, const scalar beta, const scalar x);

} // End namespace standardNormal
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
