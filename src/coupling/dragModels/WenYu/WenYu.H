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
    Foam::dragModels::WenYu

Group
    grpDragModels

Description
    Drag of Wen & Yu (1966): the single-sphere drag at the superficial
    velocity times the voidage function \f$\alpha^{-3.65}\f$ (Wen and
    Yu's \f$\alpha^{-4.65}\f$ applies to the total fluid force, of which
    the drag of formulation A is \f$\alpha\f$ times), in the two-fluid
    form of Gidaspow (1994),
    \f[
        \beta = \frac{3}{4} C_d \frac{\alpha\phi\rho U_r}{d}\alpha^{-2.65},
        \qquad
        C_d = \frac{24}{Re}\left(1 + 0.15\,Re^{0.687}\right)\ (Re < 1000),
        \quad 0.44\ (Re \ge 1000),
    \f]
    i.e. \f$\mathbf{F}_{d,A} = V_p\beta/\phi\,(\mathbf{u} - \mathbf{v})\f$ and
    \f[
        F = \frac{C_d Re}{24}\,\alpha^{-3.65},\qquad
        K_A = 3\pi\mu d\, \frac{C_d Re}{24}\,\alpha^{-2.65}
    \f]
    with \f$Re = \alpha\rho d U_r/\mu\f$. At \f$\alpha\f$ = 1 it is
    SchillerNaumann.

    Validity: correlated from fluidisation and sedimentation data; used for
    dilute to moderately dense suspensions, \f$\alpha \gtrsim 0.8\f$ (below,
    Gidaspow switches to Ergun); overpredicts the drag of packed beds.

    References:
    \verbatim
        Wen, C. Y., Yu, Y. H. (1966). Mechanics of fluidization. Chem. Eng.
        Prog. Symp. Ser. 62, 100-111.

        Gidaspow, D. (1994). Multiphase flow and fluidization: continuum
        and kinetic theory descriptions. Academic Press, San Diego.
    \endverbatim

Usage
    \table
        Property | Description                         | Required | Default
        drag     | WenYu                                | yes |
        alphaMin | Lower limit of the gas fraction (see dragModel) | no | 0.3
    \endtable

    \verbatim
    drag            WenYu;
    \endverbatim

SourceFiles
    WenYu.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_WenYu_H
#define dragModels_WenYu_H

#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class WenYu Declaration
\*---------------------------------------------------------------------------*/

class WenYu
:
    public dragLaw<WenYu>
{
public:

    //- Runtime type information
    TypeName("WenYu");


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        WenYu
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
            return sphereFactor(Re)*std::pow(alpha, -3.65);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
