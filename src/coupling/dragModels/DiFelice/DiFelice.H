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
    Foam::dragModels::DiFelice

Group
    grpDragModels

Description
    Drag of Di Felice (1994): the single-sphere drag of Dallavalle at the
    superficial velocity times a voidage function whose exponent depends on
    Re,
    \f[
        \mathbf{F}_{d,A} = \frac{1}{2}C_d\rho\frac{\pi d^2}{4}\alpha^2 U_r
        (\mathbf{u} - \mathbf{v})\,\alpha^{-\chi},\qquad
        C_d = \left(0.63 + \frac{4.8}{\sqrt{Re}}\right)^2,
    \f]
    \f[
        \chi = 3.7 - 0.65\exp\left(-\frac{(1.5 - \log_{10}Re)^2}{2}\right),
        \qquad
        F = \frac{(0.63\sqrt{Re} + 4.8)^2}{24}\,\alpha^{-\chi},
    \f]
    \f$Re = \alpha\rho d U_r/\mu\f$. Dallavalle's \f$C_d\f$ tends to
    23.04/Re, not 24/Re, as Re tends to 0: F(0, 1) = 0.96, the Stokes drag
    4 % low.

    Validity: fitted to fluidisation and sedimentation data for
    \f$10^{-2} < Re < 10^4\f$ and the whole range of \f$\alpha\f$ of
    fluidised suspensions (about 0.4 to 1); the law of Xu & Yu's and
    Zhou et al.'s CFD-DEM.

    Reference:
    \verbatim
        Di Felice, R. (1994). The voidage function for fluid-particle
        interaction systems. Int. J. Multiphase Flow 20, 153-159.
    \endverbatim

Usage
    \table
        Property | Description                         | Required | Default
        drag     | DiFelice                             | yes |
        alphaMin | Lower limit of the gas fraction (see dragModel) | no | 0.3
    \endtable

    \verbatim
    drag            DiFelice;
    \endverbatim

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_DiFelice_H
#define dragModels_DiFelice_H

#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class DiFelice Declaration
\*---------------------------------------------------------------------------*/

class DiFelice
:
    public dragLaw<DiFelice>
{
public:

    //- Runtime type information
    TypeName("DiFelice");


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        DiFelice
        (
            const dictionary& dict,
            const dictionary& coeffs,
            const formulation form
        );


    // Member Functions

        //- Dimensionless drag F(Re, alpha, y) (see dragModel)
        inline scalar correlation
        (
            const scalar Re,
            const scalar alpha,
            const scalar y
        ) const
        {
            // At Re = 0, log10 is -inf and chi 3.7: both limits are finite
            const scalar logRe = std::log10(Re > 0 ? Re : VSMALL);
            const scalar chi =
                3.7 - 0.65*std::exp(-0.5*(1.5 - logRe)*(1.5 - logRe));
            const scalar s = 0.63*std::sqrt(Re) + 4.8;
            return s*s/24*std::pow(alpha, -chi);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
