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
    Foam::dragModels::KochHill

Group
    grpDragModels

Description
    Drag of Koch & Hill (2001), fitted to the lattice-Boltzmann simulations
    of Hill, Koch & Ladd (2001) of random arrays of spheres, in the form
    CFDEM uses. With \f$\phi = 1 - \alpha\f$ and
    \f$Re = \alpha\rho d U_r/\mu\f$:
    \f[
        F_{KH} = F_0(\phi) + \frac{1}{2}F_3(\phi)\,Re,\qquad
        F = \alpha F_{KH},
    \f]
    \f[
        F_0 = \left\{
        \begin{array}{ll}
            \dfrac{1 + 3\sqrt{\phi/2} + \frac{135}{64}\phi\ln\phi
                + 16.14\,\phi}
                {1 + 0.681\,\phi - 8.48\,\phi^2 + 8.16\,\phi^3}
                & \phi < 0.4\\[2ex]
            \dfrac{10\,\phi}{(1 - \phi)^3} & \phi \ge 0.4
        \end{array}\right.,\qquad
        F_3 = 0.0673 + 0.212\,\phi + \frac{0.0232}{(1 - \phi)^5}.
    \f]
    \f$F_{KH}\f$ is the total fluid force (drag and pressure gradient)
    normalised by the superficial Stokes drag; the drag of formulation A is
    \f$\alpha\f$ times it (van der Hoef et al. 2005), hence
    \f$K_A = 3\pi\mu d\,\alpha^2 F_{KH}\f$. The Re/2 is Koch and Hill's
    Reynolds number of the radius. \f$F_0\f$ jumps by 1 % at
    \f$\phi\f$ = 0.4 (18.33 below, 18.52 above); \f$F_0(0) = 1\f$.

    Validity: \f$0.1 \lesssim \phi \lesssim 0.6\f$ and moderate Re (the
    simulations reach Re of order 100); the linear Re term is the
    inertial branch of Hill et al., which overestimates the drag below
    Re of about 20 at high \f$\phi\f$ and in the dilute limit gives
    \f$1 + 0.045\,Re\f$ instead of Schiller-Naumann.

    References:
    \verbatim
        Koch, D. L., Hill, R. J. (2001). Inertial effects in suspension and
        porous-media flows. Annu. Rev. Fluid Mech. 33, 619-647.

        Hill, R. J., Koch, D. L., Ladd, A. J. C. (2001). Moderate-Reynolds-
        number flows in ordered and random arrays of spheres. J. Fluid
        Mech. 448, 243-278.
    \endverbatim

Usage
    \table
        Property | Description                         | Required | Default
        drag     | KochHill                             | yes |
        alphaMin | Lower limit of the gas fraction (see dragModel) | no | 0.3
    \endtable

    \verbatim
    drag            KochHill;
    \endverbatim

SourceFiles
    KochHill.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_KochHill_H
#define dragModels_KochHill_H

#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                          Class KochHill Declaration
\*---------------------------------------------------------------------------*/

class KochHill
:
    public dragLaw<KochHill>
{
public:

    //- Runtime type information
    TypeName("KochHill");


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        KochHill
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
            const scalar phi = 1 - alpha;
            scalar F0;
            if (phi < 0.4)
            {
                const scalar phiLnPhi = phi > 0 ? phi*std::log(phi) : 0;
                F0 =
                    (
                        1 + 3*std::sqrt(0.5*phi) + 135.0/64.0*phiLnPhi
                      + 16.14*phi
                    )
                   /(1 + phi*(0.681 + phi*(-8.48 + 8.16*phi)));
            }
            else
            {
                F0 = 10*phi/(alpha*alpha*alpha);
            }
            const scalar F3 = 0.0673 + 0.212*phi + 0.0232/std::pow(alpha, 5);
            return alpha*(F0 + 0.5*F3*Re);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
