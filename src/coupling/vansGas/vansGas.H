/*---------------------------------------------------------------------------*\
Class
    Foam::vansGas

Description
    The gas of a CFD-DEM run: incompressible, laminar, volume-averaged
    Navier-Stokes equations (VANS) with the gas volume fraction alpha,
    solved by PIMPLE (pressure-velocity coupling as OpenFOAM's DPMFoam):
    \f[
        \frac{\partial \alpha}{\partial t} + \nabla\cdot(\alpha U) = 0
    \f]
    \f[
        \frac{\partial (\alpha U)}{\partial t} + \nabla\cdot(\alpha U U)
      - \nabla\cdot(\alpha \nu \nabla U + \alpha\nu(\nabla U)^T_{dev})
      = -\nabla p + \alpha g
      - \frac{K_{sl}}{\rho}(U - U^*) - \frac{f_p}{\rho}
    \f]
    with the kinematic pressure p = P/rho [m^2/s^2] (hydrostatic part
    included), the gas density rho [kg/m^3] and kinematic viscosity nu
    [m^2/s] of constant/transportProperties, gravity g of constant/g.
    The particles' momentum exchange enters semi-implicitly: f_p [N/m^3] is
    the force density the gas exerted on the particles over the fluid step
    (their impulse divided by the step), K_sl [kg/(m^3 s)] its implicit
    coefficient, U* the gas velocity the particles saw; at U = U* the gas
    loses exactly what the particles gained.

    Face fluxes (the face force balance): (K_sl/rho) U* goes with the
    implicit (K_sl/rho) U into H (they cancel on the faces as in the cells
    at U = U*), f_p/rho and gravity are multiplied by the face 1/A as the
    pressure gradient is, and alpha HbyA (the superficial velocity,
    continuous through a jump of alpha) is interpolated, with the
    ddtCorr of alpha U. In a steady flow the face pressure gradient is
    then the face value of the force: the pressure drop over a bed is the
    force the gas exchanged with the particles (doc/coupling.md 2.2).

    Fields: U [m/s] and p [m^2/s^2] read from the time directory (any
    OpenFOAM boundary conditions; fixedFluxPressure where the flux is
    given), phi (flux, read if present), and the written results alpha
    (gas volume fraction), Ksl and Fp (f_p). PIMPLE controls from
    system/fvSolution (nOuterCorrectors, nCorrectors,
    nNonOrthogonalCorrectors, pRefCell/pRefPoint, pRefValue).

SourceFiles
    vansGas.C
\*---------------------------------------------------------------------------*/
#ifndef vansGas_H
#define vansGas_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "pimpleControl.H"
#include "dimensionedScalar.H"

namespace Foam
{

class vansGas
{
    const fvMesh& mesh_;
    dimensionedScalar rho_;
    dimensionedScalar nu_;
    dimensionedVector g_;
    pimpleControl pimple_;
    volVectorField U_;
    volScalarField p_;
    surfaceScalarField phi_;
    volScalarField alpha_;
    //- Superficial flux alpha_f phi of the last step (its old time is the
    //- ddtCorr's)
    surfaceScalarField alphaPhi_;
    volScalarField Ksl_;
    volVectorField Fp_;
    //- Gas velocity the particles saw (start of the step)
    volVectorField Ustar_;
    label pRefCell_;
    scalar pRefValue_;
    scalar cumulativeContErr_;

public:

    //- Read the gas fields and properties of the mesh's case
    vansGas(const fvMesh& mesh, const vector& g);

    const dimensionedScalar& rho() const { return rho_; }
    const dimensionedScalar& nu() const { return nu_; }
    const volVectorField& U() const { return U_; }
    const volScalarField& p() const { return p_; }
    const surfaceScalarField& phi() const { return phi_; }
    volScalarField& alpha() { return alpha_; }
    const volScalarField& alpha() const { return alpha_; }
    volScalarField& Ksl() { return Ksl_; }
    volVectorField& Fp() { return Fp_; }

    //- Remember the gas velocity the particles see in this step
    void storeUstar() { Ustar_ = U_; }

    //- The cell vector of a face field, (sum_f n_f S_f)^-1 & sum_f n_f phi_f
    //  (the formula of fvc::reconstruct, exact for the flux of a uniform
    //  vector), evaluated without fvc::reconstruct's aliasing (see .C)
    static tmp<volVectorField> reconstruct(const surfaceScalarField& phi);

    //- Largest Courant number of the current flux
    scalar CourantNumber() const;

    //- Advance the gas one fluid step (alpha, Ksl, Fp set)
    void solve();
};

} // End namespace Foam

#endif
