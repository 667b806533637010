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
    Foam::psdModels::uniform

Group
    grpPsdModels

Description
    Uniform distribution of the diameter on \f$[a, b]\f$ =
    [minDiameter, maxDiameter] [m].

    Number basis:
    \f[
        f_n(d) = \frac{1}{b - a}, \quad
        F_n(d) = \frac{d - a}{b - a}, \quad
        \bar d_n = \frac{a + b}{2}, \quad
        \sigma_n = \frac{b - a}{\sqrt{12}}
    \f]
    sampled as \f$d = a + (b - a) u\f$.

    Mass basis (uniform mass per size interval, e.g. a flat sieve curve):
    the number density is \f$f_n \propto d^{-3}\f$,
    \f[
        F_n(d) = \frac{a^{-2} - d^{-2}}{a^{-2} - b^{-2}}
    \f]
    tabulated and sampled as described in psdModel.

Usage
    \table
        Property    | Description                         | Required | Default
        type        | uniform                             | yes      |
        minDiameter | Lower bound a [m], > 0              | yes      |
        maxDiameter | Upper bound b [m], > minDiameter    | yes      |
        basis       | number or mass                      | no       | number
    \endtable

    Example:
    \verbatim
    sizeDistribution
    {
        type        uniform;
        minDiameter 1e-3;
        maxDiameter 3e-3;
    }
    \endverbatim

SourceFiles
    uniform.C

\*---------------------------------------------------------------------------*/

#ifndef psdModels_uniform_H
#define psdModels_uniform_H

#include "psdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{

/*---------------------------------------------------------------------------*\
                           Class uniform Declaration
\*---------------------------------------------------------------------------*/

class uniform
:
    public psdModel
{
protected:

    // Protected Member Functions

        //- Constant density of the given basis
        virtual scalar basisPdf(const scalar d) const;


public:

    //- Runtime type information
    TypeName("uniform");


    // Constructors

        //- Construct from dictionary
        explicit uniform(const dictionary& dict);


    //- Destructor
    virtual ~uniform() = default;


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
