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
    Foam::psdModels::fixed

Group
    grpPsdModels

Description
    Monodisperse particles: every particle has the diameter \f$d\f$ [m].

    \f[
        F_n(x) = 0 \text{ for } x < d, \qquad F_n(x) = 1 \text{ for } x \ge d
    \f]

    The bounds are \f$d_{min} = d_{max} = d\f$, the number mean and the
    mass mean are \f$d\f$ and the standard deviation is 0. The basis has no
    effect (number and mass distributions of one size are the same).

Usage
    \table
        Property | Description                      | Required | Default
        type     | fixed                            | yes      |
        diameter | Particle diameter [m], > 0       | yes      |
        basis    | number or mass (no effect)       | no       | number
    \endtable

    Example:
    \verbatim
    sizeDistribution
    {
        type        fixed;
        diameter    2e-3;
    }
    \endverbatim

SourceFiles
    fixed.C

\*---------------------------------------------------------------------------*/

#ifndef psdModels_fixed_H
#define psdModels_fixed_H

#include "psdModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{

/*---------------------------------------------------------------------------*\
                            Class fixed Declaration
\*---------------------------------------------------------------------------*/

class fixed
:
    public psdModel
{
public:

    //- Runtime type information
    TypeName("fixed");


    // Constructors

        //- Construct from dictionary
        explicit fixed(const dictionary& dict);


    //- Destructor
    virtual ~fixed() = default;


    // Member Functions

        //- Return the diameter [m]
        virtual scalar sample(std::mt19937_64& gen) const;

        //- The diameter [m]
        virtual scalar numberMean() const;

        //- Zero
        virtual scalar numberStdDev() const;

        //- The diameter [m]
        virtual scalar massMean() const;

        //- Step at the diameter
        virtual scalar cdf(const scalar d) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace psdModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
