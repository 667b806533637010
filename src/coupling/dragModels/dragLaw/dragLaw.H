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
    Foam::dragLaw

Group
    grpDragModels

Description
    The shared part of every drag law, instantiated per law (CRTP): the
    law Law derives from dragLaw<Law> and defines only

    \verbatim
        inline scalar correlation
        (
            const scalar Re,
            const scalar alpha,
            const scalar y
        ) const;
    \endverbatim

    the dimensionless drag F of dragModel. This class turns it into the
    implicit coefficient \f$K = 3\pi\mu d\,\alpha F\f$ (divided by
    \f$\alpha\f$ for formulation B) after limiting \f$\alpha\f$, one
    particle at a time or in a loop over arrays in which the correlation is
    inlined: one virtual call per batch, none per particle. (Measured by
    dragBench: the dispatch is within noise of the cost, which is that of
    the correlations' powers and logarithms, 10-50 ns per particle.)

\*---------------------------------------------------------------------------*/

#ifndef dragLaw_H
#define dragLaw_H

#include "dragModel.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class dragLaw Declaration
\*---------------------------------------------------------------------------*/

template<class Law>
class dragLaw
:
    public dragModel
{
    // Private Member Functions

        //- The law
        const Law& law() const
        {
            return static_cast<const Law&>(*this);
        }

        //- K of one particle, alpha already limited
        inline scalar Klimited
        (
            const scalar rho,
            const scalar mu,
            const scalar d,
            const scalar alpha,
            const scalar magUr,
            const scalar y
        ) const
        {
            const scalar Re = alpha*rho*d*magUr/mu;
            // K_B = K_A/alpha: the factor alpha of K_A left out
            const scalar K =
                3*constant::mathematical::pi*mu*d
               *law().correlation(Re, alpha, y);
            return formulation_ == formulation::A ? K*alpha : K;
        }


public:

    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        dragLaw
        (
            const dictionary& dict,
            const dictionary& coeffs,
            const formulation form
        )
        :
            dragModel(dict, coeffs, form)
        {}


    // Member Functions

        //- Dimensionless drag F of the law
        scalar F
        (
            const scalar Re,
            const scalar alpha,
            const scalar y = 1
        ) const override
        {
            return law().correlation(Re, alpha, y);
        }

        //- Implicit coefficient K [kg/s] of one particle
        scalar K
        (
            const scalar rho,
            const scalar mu,
            const scalar d,
            const scalar alpha,
            const scalar magUr,
            const scalar y = 1
        ) const override
        {
            return Klimited(rho, mu, d, limitAlpha(alpha), magUr, y);
        }

        //- Implicit coefficients K [kg/s] of many particles; returns the
        //  number of gas fractions raised to alphaMin
        label K
        (
            const scalar rho,
            const scalar mu,
            const UList<scalar>& d,
            const UList<scalar>& alpha,
            const UList<scalar>& magUr,
            const UList<scalar>& y,
            UList<scalar>& K
        ) const override
        {
            const label n = d.size();
            if
            (
                alpha.size() != n || magUr.size() != n || K.size() != n
             || (y.size() != n && !y.empty())
            )
            {
                FatalErrorInFunction
                    << "Sizes differ: " << n << " diameters, "
                    << alpha.size() << " gas fractions, " << magUr.size()
                    << " slip speeds, " << y.size() << " size ratios, "
                    << K.size() << " coefficients" << abort(FatalError);
            }

            const bool mono = y.empty();
            label nLimited = 0;
            for (label i = 0; i < n; ++i)
            {
                const scalar a = limitAlpha(alpha[i]);
                nLimited += (alpha[i] < alphaMin_);
                K[i] = Klimited
                (
                    rho, mu, d[i], a, magUr[i], mono ? 1 : y[i]
                );
            }
            return nLimited;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
