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
    Foam::dragModel

Group
    grpDragModels

Description
    Abstract base class of the run-time selectable gas-particle drag laws of
    the CFD-DEM coupling (keyword \c drag, or \c dragModel, of the coupling
    dictionary). No mesh is needed: the coupling passes the gas fraction
    and the slip speed at each particle.

    Notation: \f$\alpha\f$ gas volume fraction, \f$\phi = 1 - \alpha\f$
    solids fraction, \f$\rho, \mu\f$ gas density and dynamic viscosity,
    \f$d\f$ particle diameter, \f$\mathbf{u}\f$ gas and \f$\mathbf{v}\f$
    particle velocity, \f$U_r = |\mathbf{u} - \mathbf{v}|\f$ the slip speed.

    Every law implements only its correlation, the dimensionless drag
    \f$F(Re, \alpha, y)\f$: the drag of formulation A (below) normalised by
    the Stokes drag at the superficial slip velocity,
    \f[
        F = \frac{|\mathbf{F}_{d,A}|}{3\pi\mu d\,\alpha U_r},\qquad
        Re = \frac{\alpha\rho d U_r}{\mu},
    \f]
    the normalisation of van der Hoef et al. (2005) and Beetstra et al.
    (2007). An isolated sphere in Stokes flow has F = 1. \f$y = d/\langle
    d\rangle\f$ is the size of the particle relative to the local Sauter
    mean diameter (used by BeetstraVanDerHoef only; 1 for a monodisperse
    bed). The drag coefficient of the slip velocity follows as
    \f$C_d = 24\alpha^2 F/Re\f$ (Cd()).

    This class owns what the laws share:
      - the limiting of the gas fraction: \f$\alpha \leftarrow
        \min(\max(\alpha, \alpha_{min}), 1)\f$ before anything is computed;
      - the Reynolds number above;
      - the per-particle implicit coefficient \f$K\f$ [kg/s] with
        \f$\mathbf{F}_d = K(\mathbf{u} - \mathbf{v})\f$, meant for the
        engine's force seam as the implicit part (like the Sp of
        OpenFOAM's forceSuSp; the explicit part is \f$K\mathbf{u}\f$):
        \f[
            K_A = 3\pi\mu d\,\alpha F(Re, \alpha, y),\qquad
            K_B = K_A/\alpha;
        \f]
      - the loop over arrays of particles, K(), instantiated once per law
        with the correlation inlined (dragLaw), so that one virtual call
        serves the whole cloud;
      - the force of the gas pressure field that goes with the formulation
        (pressureForce()).

    Formulations (Zhou, Kuang, Chu & Yu 2010; CFDEM's modelType A / B):
      - \b A (set II of Zhou et al.): the gas momentum equation carries
        \f$-\alpha\nabla p\f$ and \f$-\mathbf{f}_{pf}\f$ with
        \f$\mathbf{f}_{pf} = \sum_i \mathbf{F}_{d,i}/V_{cell}\f$; each
        particle feels the drag \f$K_A(\mathbf{u} - \mathbf{v})\f$ and the
        pressure-gradient force \f$-V_p\nabla p\f$ (which contains the
        buoyancy, p being the full pressure with its hydrostatic part).
      - \b B (set I): the gas momentum equation carries \f$-\nabla p\f$
        and the particles' total fluid force; each particle feels
        \f$K_B(\mathbf{u} - \mathbf{v})\f$, the drag of A divided by
        \f$\alpha\f$ (it contains the part of the pressure gradient that
        drives the slip), and only the buoyancy of the gas weight,
        \f$-\rho V_p\mathbf{g}\f$.
    The correlations of every law are those of formulation A (the drag
    without the pressure-gradient force, as a two-fluid model's
    \f$\beta\f$ with \f$\mathbf{F}_{d,A} = V_p\beta/\phi\,(\mathbf{u} -
    \mathbf{v})\f$); B is derived from them as CFDEM does.

    References:
    \verbatim
        Zhou, Z. Y., Kuang, S. B., Chu, K. W., Yu, A. B. (2010). Discrete
        particle simulation of particle-fluid flow: model formulations and
        their applicability. J. Fluid Mech. 661, 482-510.

        van der Hoef, M. A., Beetstra, R., Kuipers, J. A. M. (2005).
        Lattice-Boltzmann simulations of low-Reynolds-number flow past
        mono- and bidisperse arrays of spheres. J. Fluid Mech. 528,
        233-254.
    \endverbatim

Usage
    Keywords of the coupling dictionary:
    \table
        Property  | Description                                 | Required | Default
        drag      | Law: SchillerNaumann, WenYu, Gidaspow, DiFelice, KochHill, BeetstraVanDerHoef | yes (or dragModel) |
        dragModel | Synonym of drag (give one of the two)       | no  |
        alphaMin  | Lower limit of the gas fraction seen by the drag, in (0, 1) | no | 0.3
        <law>Coeffs | Sub-dictionary of the law's own entries (may also hold alphaMin) | no | empty
    \endtable

    The default alphaMin = 0.3 lies below the gas fraction of random close
    packing (0.36), so that physical packings are never limited; the limit guards the laws'
    \f$\alpha^{-n}\f$ against void fractions of a coarse mesh.

    Example:
    \verbatim
    drag            BeetstraVanDerHoef;
    alphaMin        0.3;
    BeetstraVanDerHoefCoeffs
    {
        polydisperse    true;
    }
    \endverbatim

SourceFiles
    dragModel.C
    dragModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef dragModel_H
#define dragModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "Enum.H"
#include "scalarField.H"
#include "labelList.H"
#include "vector.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
public:

    // Public data types

        //- Momentum-equation formulation (Zhou et al. 2010)
        enum class formulation { A, B };

        //- Names of the formulations
        static const Enum<formulation> formulationNames;

        //- Default lower limit of the gas fraction
        static constexpr scalar alphaMinDefault = 0.3;


protected:

    // Protected data

        //- Lower limit of the gas fraction []
        scalar alphaMin_;

        //- Formulation of the momentum exchange
        formulation formulation_;


public:

    //- Runtime type information
    TypeName("dragModel");


    // Declare runtime constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (
                const dictionary& dict,
                const dictionary& coeffs,
                const formulation form
            ),
            (dict, coeffs, form)
        );


    // Constructors

        //- Construct from the coupling dictionary and the law's Coeffs
        //  (reads and checks alphaMin)
        dragModel
        (
            const dictionary& dict,
            const dictionary& coeffs,
            const formulation form
        );

        //- No copy construct
        dragModel(const dragModel&) = delete;

        //- No copy assignment
        void operator=(const dragModel&) = delete;


    //- Select by keyword drag (or dragModel) of the coupling dictionary,
    //  for the formulation the coupling has read (its keyword formulation;
    //  formulationNames converts it)
    static autoPtr<dragModel> New
    (
        const dictionary& dict,
        const formulation form
    );


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- Lower limit of the gas fraction
        scalar alphaMin() const
        {
            return alphaMin_;
        }

        //- Formulation
        formulation form() const
        {
            return formulation_;
        }

        //- Gas fraction limited to [alphaMin, 1]
        scalar limitAlpha(const scalar alpha) const
        {
            return alpha < alphaMin_ ? alphaMin_ : (alpha > 1 ? 1 : alpha);
        }

        //- Reynolds number of the superficial slip velocity
        static scalar Re
        (
            const scalar rho,
            const scalar mu,
            const scalar d,
            const scalar alpha,
            const scalar magUr
        )
        {
            return alpha*rho*d*magUr/mu;
        }

        //- Schiller-Naumann factor Cd Re/24 of a single sphere:
        //  1 + 0.15 Re^0.687 for Re < 1000, 0.44 Re/24 above
        static scalar sphereFactor(const scalar Re)
        {
            return Re < 1000 ? 1 + 0.15*std::pow(Re, 0.687) : 0.44*Re/24;
        }

        //- Dimensionless drag F of the law (formulation A); alpha is used
        //  as given (not limited)
        virtual scalar F
        (
            const scalar Re,
            const scalar alpha,
            const scalar y = 1
        ) const = 0;

        //- Drag coefficient of the slip velocity, 24 alpha^2 F/Re
        scalar Cd(const scalar Re, const scalar alpha, const scalar y = 1)
        const;

        //- Implicit coefficient K [kg/s] of one particle, for the chosen
        //  formulation, alpha limited
        virtual scalar K
        (
            const scalar rho,
            const scalar mu,
            const scalar d,
            const scalar alpha,
            const scalar magUr,
            const scalar y = 1
        ) const = 0;

        //- Implicit coefficients K [kg/s] of many particles. y may be
        //  empty (monodisperse: y = 1). Returns how many gas fractions were
        //  below alphaMin (raised to it); those above 1 (an overshoot of
        //  the interpolation) are capped at 1 without being counted.
        virtual label K
        (
            const scalar rho,
            const scalar mu,
            const UList<scalar>& d,
            const UList<scalar>& alpha,
            const UList<scalar>& magUr,
            const UList<scalar>& y,
            UList<scalar>& K
        ) const = 0;

        //- Force of the gas pressure on a particle of volume Vp that goes
        //  with the formulation: -Vp grad(p) (A) or -rho Vp g (B). gradp is
        //  the gradient of the full pressure [Pa/m].
        vector pressureForce
        (
            const scalar Vp,
            const vector& gradp,
            const scalar rho,
            const vector& g
        ) const
        {
            return formulation_ == formulation::A ? -Vp*gradp : -rho*Vp*g;
        }

        //- Local Sauter mean diameter sum(d^3)/sum(d^2) of the particles
        //  of each cell (cell[i] of particle i, -1: not located), and the
        //  ratio y_i = d_i/<d> of every particle (1 if not located)
        static void diameterRatios
        (
            const labelUList& cell,
            const UList<scalar>& d,
            const label nCells,
            UList<scalar>& dSauter,
            UList<scalar>& y
        );

        //- Write a one-line summary
        virtual void report(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
