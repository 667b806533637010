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
    Foam::psdModels::normal

Group
    grpPsdModels

Description
    Normal distribution of the diameter with mean \f$\mu\f$ [m] and standard
    deviation \f$\sigma\f$ [m] (of the untruncated distribution), truncated
    to \f$[a, b]\f$ = [minDiameter, maxDiameter]:

    \f[
        f(d) = \frac{\phi(z)}{\sigma\,[\Phi(\beta) - \Phi(\alpha)]},\quad
        z = \frac{d - \mu}{\sigma},\quad
        \alpha = \frac{a - \mu}{\sigma},\quad
        \beta = \frac{b - \mu}{\sigma}
    \f]

    with \f$\phi, \Phi\f$ the standard normal density and CDF. The moments
    of the truncated number distribution are (computed by quadrature, see
    psdModel; closed form for reference)

    \f[
        \bar d_n = \mu + \sigma \frac{\phi(\alpha) - \phi(\beta)}{Z},\quad
        \sigma_n^2 = \sigma^2 \left[1 + \frac{\alpha\phi(\alpha)
          - \beta\phi(\beta)}{Z}
          - \left(\frac{\phi(\alpha) - \phi(\beta)}{Z}\right)^2\right]
    \f]

    with \f$Z = \Phi(\beta) - \Phi(\alpha)\f$. Number basis: sampled by the
    inverse CDF, \f$d = \mu + \sigma \Phi^{-1}(\Phi(\alpha) + uZ)\f$ (see
    standardNormal). Mass basis: f is the mass density, converted as
    described in psdModel.

Usage
    \table
        Property          | Description                     | Required | Default
        type              | normal                          | yes      |
        mean              | Mean mu [m], in [minDiameter, maxDiameter] | yes |
        standardDeviation | Standard deviation sigma [m], > 0 | yes    |
        minDiameter       | Lower bound a [m], > 0          | yes      |
        maxDiameter       | Upper bound b [m], > minDiameter | yes     |
        basis             | number or mass                  | no       | number
    \endtable

    Example:
    \verbatim
    sizeDistribution
    {
        type                normal;
        mean                1.5e-3;
        standardDeviation   0.2e-3;
        minDiameter         1.0e-3;
        maxDiameter         2.0e-3;
    }
    \endverbatim

SourceFiles
    normal.C

\*---------------------------------------------------------------------------*/

#ifndef psdModels_normal_H
#define psdModels_normal_H

#include "psdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{

/*---------------------------------------------------------------------------*\
                            Class normal Declaration
\*---------------------------------------------------------------------------*/

class normal
:
    public psdModel
{
    // Private data

        //- Mean of the untruncated distribution [m]
        const scalar mu_;

        //- Standard deviation of the untruncated distribution [m]
        const scalar sigma_;

        //- Standardised lower bound []
        scalar alpha_;

        //- Standardised upper bound []
        scalar beta_;


protected:

    // Protected Member Functions

        //- Unnormalised normal density of the given basis
        virtual scalar basisPdf(const scalar d) const;


public:

    //- Runtime type information
    TypeName("normal");


    // Constructors

        //- Construct from dictionary
        explicit normal(const dictionary& dict);


    //- Destructor
    virtual ~normal() = default;


    // Member Functions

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
