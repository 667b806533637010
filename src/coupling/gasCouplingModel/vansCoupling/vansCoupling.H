/*---------------------------------------------------------------------------*\
Class
    Foam::vansCoupling

Description
    CFD-DEM coupling with a gas solved by the volume-averaged Navier-Stokes
    equations (vansGas); the base of the oneWay and twoWay models.

    Each fluid step (controlDict deltaT, adjustable by a Courant limit):
      1. particles -> mesh: every particle is located (its cell field,
         walking from its last cell) and the gas fraction is
         alpha = max(1 - alpha_p, alphaMin), alpha_p the solid volume
         fraction of the selected voidFractionModel (centre, divided,
         kernel; clipped cells counted and reported);
      2. gas -> particles: the gas velocity, gas fraction and pressure
         gradient interpolated to the particle (particleInterpolation:
         cell or cellPoint), and the particle's size relative to its
         cell's Sauter mean, into particle fields, frozen over the step
         (gasParticleForce); the velocity is that of the fluxes,
         reconstruct(alpha_f phi)/alpha, not the cell-centred U, which
         oscillates next to a jump of the drag (a bed's edge); with
         dragUpdate fluidStep (default) also the drag law's implicit
         coefficient K of each particle at its slip at the start of the
         step, frozen with the gas over the step (the force K (u - v) uses
         the current particle velocity); with demStep K is evaluated at
         every DEM step;
      3. the DEM sub-cycles N equal steps to the end of the fluid step, N
         the fewest within the DEM step's limit (demCloud::subCycle); the
         gas force (drag law + the formulation's pressure force) acts
         inside the integrator with the current particle velocity;
      4. the particles are located and alpha updated again, and (twoWay)
         each particle's impulse from the gas over the step, divided by
         the fluid step, and its time-averaged implicit coefficient are
         spread with the void fraction's weights into Fp [N/m^3] and Ksl
         [kg/(m^3 s)]: the gas
         loses, at U = U*, exactly the momentum the particles gained (the
         log prints both sums);
      5. the gas advances one PIMPLE step (vansGas).
    oneWay: the gas is solved with alpha = 1 and no exchange (it does not
    feel the particles); the particles feel it, with their own solid
    fraction in the drag law.

    Formulations (formulation A | B; Zhou et al. 2010, J. Fluid Mech.
    661, set II / set I): the particles feel the drag of A plus
    -V_p grad P (A), or the drag of A divided by alpha plus -rho V_p g
    (B) (see dragModel). The gas momentum equation carries -grad p and
    the particles' total gas force, so that momentum is exchanged exactly;
    in A this is -alpha grad p - f_drag up to the difference between
    sum(V_p grad P)/V_cell and (1 - alpha) grad P.

Usage
    In demProperties:
    \table
        Property      | Description                           | Required | Default
        gasCoupling   | oneWay or twoWay                      | yes      |
        formulation   | A or B                                | no       | A
        drag          | drag law (see dragModel)              | yes      |
        alphaMin      | lower limit of the gas fraction, in (0, 1) | no  | 0.3
        voidFraction  | dictionary, see voidFractionModel     | no       | { type centre; }
        interpolation | cell or cellPoint                     | no       | cell
        dragUpdate    | drag coefficient per demStep or fluidStep | no   | fluidStep
    \endtable
    \verbatim
    gasCoupling twoWay;
    twoWayCoeffs
    {
        formulation A;
        drag        Gidaspow;
        alphaMin    0.3;
        voidFraction { type divided; }
        interpolation cellPoint;
    }
    \endverbatim
    The case needs 0/U and 0/p (kinematic, [m^2/s^2]),
    constant/transportProperties (rho, nu) and a PIMPLE dictionary in
    system/fvSolution; controlDict's adjustTimeStep, maxCo and maxDeltaT
    adjust the fluid step, kept at least the DEM step limit (one DEM step
    per fluid step; a warning, once, if the Courant limit asks for less).

SourceFiles
    vansCoupling.C
\*---------------------------------------------------------------------------*/
#ifndef vansCoupling_H
#define vansCoupling_H

#include "gasCouplingModel.H"
#include "vansGas.H"
#include "dragModel.H"
#include "particleLocator.H"
#include "voidFractionModel.H"
#include "particleInterpolation.H"

namespace Foam
{

class gasParticleForce;

class vansCoupling
:
    public gasCouplingModel
{
public:

    //- CPU seconds of this thread in the parts of the fluid steps
    //- (profiling, off by default: two clock reads per part)
    struct cpuTimes
    {
        //- DEM sub-steps, less the gas force evaluated within them
        scalar dem = 0;
        //- Migration and locate
        scalar locate = 0;
        //- Weights, solid fraction and gas fraction
        scalar voidFraction = 0;
        //- Gas fields to the particles (with the Sauter diameters)
        scalar interpolation = 0;
        //- The gas force: drag coefficients and the per-step force
        scalar drag = 0;
        //- Impulses and coefficients spread to Fp and Ksl
        scalar exchange = 0;
        //- The PIMPLE step of the gas
        scalar fluid = 0;
        //- Fluid steps and DEM steps timed
        label fluidSteps = 0;
        label demSteps = 0;
    };

private:

    const bool twoWay_;
    vansGas gas_;
    autoPtr<dragModel> drag_;
    particleLocator locator_;
    autoPtr<voidFractionModel> voidFraction_;
    particleInterpolation interpolation_;
    dem::particleField<vector>& gasU_;
    dem::particleField<scalar>& gasAlpha_;
    dem::particleField<vector>& gasGradP_;
    dem::particleField<scalar>& gasY_;
    dem::particleField<scalar>& gasK_;

    //- Cells whose gas fraction was clipped at alphaMin (last update)
    label nClipped_;
    //- Particles outside the mesh (last locate)
    label nOutside_;
    //- The Courant limit asked for a deltaT below the DEM step (warned)
    mutable bool floorWarned_;
    //- The gas Courant number exceeded 1 with a fixed deltaT (warned)
    mutable bool courantWarned_;

    //- The gas force given to the cloud (owned by the cloud)
    gasParticleForce* force_;

    bool profile_;
    cpuTimes cpu_;

    //- Locate the particles and set the gas fraction
    void updateVoidFraction();

    //- Gas quantities to the particle fields, and the drag coefficients
    void interpolateToParticles();

    //- Particles' impulses and coefficients to Fp and Ksl; the balance
    void exchangeMomentum(const scalar dtFluid);

public:

    vansCoupling
    (
        const dictionary& dict,
        const fvMesh& mesh,
        dem::demCloud& cloud,
        const bool twoWay
    );

    label evolve(const scalar tEnd) override;

    void setDeltaT(Time& runTime) const override;

    //- The particles are located at the end of every step (step 4)
    bool locatesParticles() const override { return true; }

    const vansGas& gas() const { return gas_; }

    const particleLocator& locator() const { return locator_; }

    //- Accumulate cpuTimes from the next fluid step (on), or stop
    void profile(const bool on = true);

    const cpuTimes& cpuTime() const { return cpu_; }

    //- Zero the accumulated times
    void resetCpuTime();
};

} // End namespace Foam

#endif
