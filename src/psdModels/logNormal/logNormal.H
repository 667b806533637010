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
    Foam::psdModels::logNormal

Group
    grpPsdModels

Description
    Log-normal distribution of the diameter, truncated to \f$[a, b]\f$ =
    [minDiameter, maxDiameter]: \f$\ln d\f$ is normal with mean
    \f$\mu_{ln}\f$ and standard deviation \f$\sigma_{ln}\f$ (d in metres),

    \f[
        f(d) = \frac{1}{Z\, d\, \sigma_{ln} \sqrt{2\pi}}
               \exp\left(-\frac{(\ln d - \mu_{ln})^2}{2\sigma_{ln}^2}\right),
        \quad
        Z = \Phi(\beta) - \Phi(\alpha),\quad
        \alpha = \frac{\ln a - \mu_{ln}}{\sigma_{ln}},\quad
        \beta = \frac{\ln b - \mu_{ln}}{\sigma_{ln}}
    \f]

    The parameters are given in one of two ways:
      - \c mean \f$m\f$ and \c standardDeviation \f$s\f$ of d itself [m]
        (as in MFIX), of the untruncated distribution, converted by
        \f[
            \sigma_{ln}^2 = \ln\left(1 + (s/m)^2\right),\qquad
            \mu_{ln} = \ln m - \sigma_{ln}^2/2
        \f]
      - \c muLn and \c sigmaLn directly (\f$\mu_{ln}\f$ = ln of the median
        diameter in metres).

    The arithmetic mean \f$m = \exp(\mu_{ln} + \sigma_{ln}^2/2)\f$ must lie
    within the bounds. The raw moments of the truncated distribution are
    \f[
        E[d^k] = e^{k\mu_{ln} + k^2\sigma_{ln}^2/2}\,
        \frac{\Phi(\beta - k\sigma_{ln}) - \Phi(\alpha - k\sigma_{ln})}{Z}
    \f]
    (the library computes the moments by quadrature, see psdModel). Number
    basis: sampled by the inverse CDF of the truncated normal of ln d.
    Mass basis: f is the mass density, converted as described in psdModel.

Usage
    \table
        Property          | Description                          | Required | Default
        type              | logNormal                            | yes |
        mean              | Arithmetic mean m of d [m], > 0       | either this pair |
        standardDeviation | Standard deviation s of d [m], > 0    | or the next |
        muLn              | Mean of ln(d / 1 m) []                | or this pair |
        sigmaLn           | Standard deviation of ln d [], > 0    | |
        minDiameter       | Lower bound a [m], > 0                | yes |
        maxDiameter       | Upper bound b [m], > minDiameter      | yes |
        basis             | number or mass                        | no  | number
    \endtable

    Examples:
    \verbatim
    sizeDistribution
    {
        type                logNormal;
        mean                1e-4;
        standardDeviation   3e-5;
        minDiameter         2e-5;
        maxDiameter         5e-4;
    }

    sizeDistribution
    {
        type                logNormal;
        muLn                -9.25;
        sigmaLn             0.3;
        minDiameter         2e-5;
        maxDiameter         5e-4;
    }
    \endverbatim

SourceFiles
    logNormal.C

\*---------------------------------------------------------------------------*/

#ifndef psdModels_logNormal_H
#define psdModels_logNormal_H

#include "psdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{

/*---------------------------------------------------------------------------*\
                          Class logNormal Declaration
\*---------------------------------------------------------------------------*/

class logNormal
:
    public psdModel
{
    // Private data

        //- Mean of ln d []
        scalar muLn_;

        //- Standard deviation of ln d []
        scalar sigmaLn_;

        //- Standardised lower bound []
        scalar alpha_;

        //- Standardised upper bound []
        scalar beta_;


    // Private Member Functions

        //- Read either (mean, standardDeviation) or (muLn, sigmaLn)
        void readParameters(const dictionary& dict);


protected:

    // Protected Member Functions

        //- Unnormalised log-normal density of the given basis
        virtual scalar basisPdf(const scalar d) const;


public:

    //- Runtime type information
    TypeName("logNormal");


    // Constructors

        //- Construct from dictionary
        explicit logNormal(const dictionary& dict);


    //- Destructor
    virtual ~logNormal() = default;


    // Member Functions

        //- Mean of ln d []
        scalar muLn() const
        {
            return muLn_;
        }

        //- Standard deviation of ln d []
        scalar sigmaLn() const
        {
            return sigmaLn_;
        }

        //- Draw a diameter [m] from the number distribution
        virtual scalar sample(std::mt19937_64& gen) const;

        //- Number CDF
        virtual scalar cdf(const scalar d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace psdModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
