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
    Foam::dragModels::BeetstraVanDerHoef

Group
    grpDragModels

Description
    Drag of Beetstra, van der Hoef & Kuipers (2007), fitted to
    lattice-Boltzmann simulations of random arrays of spheres, with the
    polydisperse correction of Yin & Sundaresan (2009) as Holloway, Yin &
    Sundaresan (2010) combine them.

    Monodisperse, with \f$\phi = 1 - \alpha\f$ and the Reynolds number of
    the local Sauter mean diameter \f$\langle d\rangle\f$,
    \f$\langle Re\rangle = \alpha\rho\langle d\rangle U_r/\mu = Re/y\f$:
    \f[
        F(\phi, \langle Re\rangle) = \frac{10\,\phi}{\alpha^2}
          + \alpha^2\left(1 + 1.5\sqrt{\phi}\right)
          + \frac{0.413\,\langle Re\rangle}{24\,\alpha^2}
            \frac{\alpha^{-1} + 3\alpha\phi
                + 8.4\,\langle Re\rangle^{-0.343}}
                 {1 + 10^{3\phi}\langle Re\rangle^{-(1 + 4\phi)/2}}
    \f]
    (the drag of formulation A over the superficial Stokes drag, as
    dragModel's F). For a particle of diameter \f$d_i\f$,
    \f$y_i = d_i/\langle d\rangle\f$:
    \f[
        F_i = \frac{1}{\alpha} + \left(F - \frac{1}{\alpha}\right)
              \left(a\,y_i + (1 - a)\,y_i^2\right),\qquad
        a = 1 - 2.66\,\phi + 9.096\,\phi^2 - 11.338\,\phi^3,
    \f]
    and \f$K_{A,i} = 3\pi\mu d_i\,\alpha F_i\f$. The correction is exact
    in both limits: \f$F_i = F\f$ for \f$y_i\f$ = 1, and \f$F_i\f$ = 1
    (the Stokes drag of each sphere) as \f$\phi \to 0\f$ at Re = 0. The
    off-diagonal particle-particle friction of Holloway et al. is a
    two-fluid term that the DEM resolves by its contacts, so it is not
    included. The local \f$\langle d\rangle = \sum d^3/\sum d^2\f$ over
    the particles of a cell and \f$y_i\f$ come from
    dragModel::diameterRatios().

    Validity: \f$0.1 \le \phi \le 0.6\f$ and \f$\langle Re\rangle \le
    1000\f$ (the simulations of Beetstra et al.); F tends to 1 as
    \f$\phi\f$ and Re tend to 0. The polydisperse correction was fitted to
    bidisperse arrays with diameter ratios up to 4.

    References:
    \verbatim
        Beetstra, R., van der Hoef, M. A., Kuipers, J. A. M. (2007). Drag
        force of intermediate Reynolds number flow past mono- and
        bidisperse arrays of spheres. AIChE J. 53, 489-501.

        Yin, X., Sundaresan, S. (2009). Fluid-particle drag in low-Reynolds-
        number polydisperse gas-solid suspensions. AIChE J. 55, 1352-1368.

        Holloway, W., Yin, X., Sundaresan, S. (2010). Fluid-particle drag
        in inertial polydisperse gas-solid suspensions. AIChE J. 56,
        1995-2004.
    \endverbatim

Usage
    \table
        Property     | Description                          | Required | Default
        drag         | BeetstraVanDerHoef                    | yes |
        alphaMin     | Lower limit of the gas fraction (see dragModel) | no | 0.3
        polydisperse | In BeetstraVanDerHoefCoeffs: apply the size correction (false: y = 1 for every particle) | no | true
    \endtable

    \verbatim
    drag            BeetstraVanDerHoef;
    BeetstraVanDerHoefCoeffs
    {
        polydisperse    true;
    }
    \endverbatim

SourceFiles
    BeetstraVanDerHoef.C

\*---------------------------------------------------------------------------*/

#ifndef dragModels_BeetstraVanDerHoef_H
#define dragModels_BeetstraVanDerHoef_H

#include "dragLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                      Class BeetstraVanDerHoef Declaration
\*---------------------------------------------------------------------------*/

class BeetstraVanDerHoef
:
    public dragLaw<BeetstraVanDerHoef>
{
    // Private data

        //- Apply the polydisperse correction
        bool polydisperse_;


public:

    //- Runtime type information
    TypeName("BeetstraVanDerHoef");


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        BeetstraVanDerHoef
        (
            const dictionary& dict,
            const dictionary& coeffs,
            const formulation form
        );


    // Member Functions

        //- True if the polydisperse correction is applied
        bool polydisperse() const
        {
            return polydisperse_;
        }

        //- Monodisperse F(phi, <Re>) of Beetstra et al.
        static inline scalar monodisperse
        (
            const scalar ReMean,
            const scalar alpha
        )
        {
            const scalar phi = 1 - alpha;
            const scalar a2 = alpha*alpha;
            const scalar ia2 = 1/a2;
            // The inertial term's denominator
            // 1 + 10^(3 phi) <Re>^(-(1 + 4 phi)/2) = 1 + e^x, its powers as
            // exponentials of one logarithm; for x > 700 (<Re> near 0,
            // where the term vanishes) e^x is taken at 700 (no overflow)
            scalar inertial = 0;
            if (ReMean > 0)
            {
                const scalar lnRe = std::log(ReMean);
                const scalar x = 3*phi*2.302585092994046 - (0.5 + 2*phi)*lnRe;
                inertial =
                    (0.413/24)*ia2
                   *(
                        ReMean*(alpha*ia2 + 3*alpha*phi)
                      + 8.4*std::exp(0.657*lnRe)
                    )
                   /(1 + std::exp(x < 700 ? x : 700));
            }
            return 10*phi*ia2 + a2*(1 + 1.5*std::sqrt(phi)) + inertial;
        }

        //- Dimensionless drag F(Re, alpha, y) of a particle of relative
        //  size y (see dragModel)
        inline scalar correlation
        (
            const scalar Re,
            const scalar alpha,
            const scalar y
        ) const
        {
            if (!polydisperse_)
            {
                return monodisperse(Re, alpha);
            }
            const scalar F = monodisperse(Re/y, alpha);
            const scalar phi = 1 - alpha;
            const scalar a = 1 + phi*(-2.66 + phi*(9.096 - 11.338*phi));
            return 1/alpha + (F - 1/alpha)*(a*y + (1 - a)*y*y);
        }

        //- Write a one-line summary
        void report(Ostream& os) const override;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
