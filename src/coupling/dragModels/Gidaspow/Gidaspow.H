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
    Foam::dragModels::Gidaspow

Group
    grpDragModels

Description
    Drag of Gidaspow (1994): Ergun's packed-bed equation below
    \f$\alpha\f$ = 0.8, Wen & Yu's above (see WenYu),
    \f[
        \beta = 150\frac{\phi^2\mu}{\alpha d^2} + 1.75\frac{\phi\rho U_r}{d}
        \quad (\alpha < 0.8),
    \f]
    with \f$\mathbf{F}_{d,A} = V_p\beta/\phi\,(\mathbf{u} - \mathbf{v})\f$,
    i.e.
    \f[
        F = \frac{150\,\phi + 1.75\,Re}{18\,\alpha^2}\quad(\alpha < 0.8),
        \qquad
        F = \frac{C_d Re}{24}\,\alpha^{-3.65}\quad(\alpha \ge 0.8),
    \f]
    \f$Re = \alpha\rho d U_r/\mu\f$. The switch is a jump, as published:
    at \f$\alpha\f$ = 0.8 and Re = 0 Ergun gives F = 2.60 and Wen-Yu 2.26
    (Ergun 15 % higher; the ratio depends on Re).

    Validity: Ergun's equation is a fit of packed-bed pressure drops
    (\f$\alpha\f$ about 0.35 to 0.5, all Re), which Gidaspow extends to
    \f$\alpha\f$ = 0.8; the law is the common
    choice for bubbling beds of Geldart B and D particles. The jump can
    make a bed at \f$\alpha\f$ near 0.8 chatter; DiFelice or
    BeetstraVanDerHoef are continuous.

    References:
    \verbatim
        Ergun, S. (1952). Fluid flow through packed columns. Chem. Eng.
        Prog. 48, 89-94.

        Gidaspow, D. (1994). Multiphase flow and fluidization: continuum
        and kinetic theory descriptions. Academic Press, San Diego.
    \endverbatim

Usage
    \table
        Property | Description                         | Required | Default
        drag     | Gidaspow                             | yes |
        alphaMin | Lower limit of the gas fraction (see dragModel) | no | 0.3
    \endtable

    \verbatim
    drag            Gidaspow;
    \endverbatim

SourceFiles
    Gidaspow.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_Gidaspow_H
#define dragModels_Gidaspow_H

#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class Gidaspow Declaration
\*---------------------------------------------------------------------------*/

class Gidaspow
:
    public dragLaw<Gidaspow>
{
public:

    //- Runtime type information
    TypeName("Gidaspow");


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        Gidaspow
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
            if (alpha < 0.8)
            {
                return (150*(1 - alpha) + 1.75*Re)/(18*alpha*alpha);
            }
            return sphereFactor(Re)*std::pow(alpha, -3.65);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
