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
    Foam::dragModels::SchillerNaumann

Group
    grpDragModels

Description
    Drag of an isolated sphere (Schiller & Naumann 1933), with the Newton
    regime above Re_p = 1000, and no crowding correction:
    \f[
        F_d = 3\pi\mu d U_r\, f(Re_p),\qquad
        f = \frac{C_d Re_p}{24} = \left\{
        \begin{array}{ll}
            1 + 0.15\,Re_p^{0.687} & Re_p < 1000\\
            0.44\,Re_p/24          & Re_p \ge 1000
        \end{array}\right.,\qquad
        Re_p = \frac{\rho d U_r}{\mu} = \frac{Re}{\alpha}
    \f]
    so that \f$F = f(Re/\alpha)/\alpha\f$ and \f$K_A = 3\pi\mu d f\f$
    whatever \f$\alpha\f$. The two branches differ by 0.4 % at
    \f$Re_p\f$ = 1000.

    Validity: a single sphere, \f$Re_p\f$ up to about 2e5 (the drag crisis);
    in suspensions only when dilute (solids fraction below about 1 %),
    since the drag of neighbours is ignored.

    Reference:
    \verbatim
        Schiller, L., Naumann, A. (1933). Ueber die grundlegenden
        Berechnungen bei der Schwerkraftaufbereitung. Z. Ver. Dtsch. Ing.
        77, 318-320.
    \endverbatim

Usage
    \table
        Property | Description                         | Required | Default
        drag     | SchillerNaumann                      | yes |
        alphaMin | Lower limit of the gas fraction (see dragModel) | no | 0.3
    \endtable

    \verbatim
    drag            SchillerNaumann;
    \endverbatim

SourceFiles
    SchillerNaumann.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_SchillerNaumann_H
#define dragModels_SchillerNaumann_H

#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class SchillerNaumann Declaration
\*---------------------------------------------------------------------------*/

class SchillerNaumann
:
    public dragLaw<SchillerNaumann>
{
public:

    //- Runtime type information
    TypeName("SchillerNaumann");


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        SchillerNaumann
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
            return sphereFactor(Re/alpha)/alpha;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
