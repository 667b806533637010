/*---------------------------------------------------------------------------*\
Class
    Foam::gasParticleForce

Description
    The force of the gas on every particle of a CFD-DEM run, through the
    engine's particleForce seam: drag by the selected dragModel plus the
    pressure force of the formulation (A: -V_p grad P; B: -rho V_p g),
    \f[
        F = K (u - v) + F_p, \quad S_u = K u + F_p, \quad S_p = K,
    \f]
    with K from the drag law at the particle's gas fraction, slip speed
    and relative size y = d/<d>. The gas quantities at the particle are
    particle fields, set once per fluid step (frozen over its DEM
    sub-steps) by the coupling model: gasU [m/s], gasAlpha, gasGradP
    [Pa/m], gasY; a particle not located in the mesh (cell -1, e.g.
    inserted during the step) feels no gas force until it is located.
    K is evaluated (the coupling's dragUpdate):
      - fluidStep (default): once per fluid step, by the coupling, at the
        slip of the start of the step (particle field gasK [kg/s]), frozen
        with the gas fields; the force K (u - v) still uses the particle's current
        velocity, implicitly;
      - demStep: at every DEM step, with the particle's current
        (predicted) velocity in the slip.
    freeze() forms, once per fluid step, the pressure force (demStep) or
    the whole S_u (fluidStep) of every particle (particle field gasSu
    [N]), so that a DEM step adds at most K u to it. With fluidStep the
    force is frozen between the calls of freeze() (frozenState()): the
    cloud sums it once per fluid step, or when particles were added,
    removed, reordered or migrated, not at every DEM step.

SourceFiles
    gasParticleForce.C
\*---------------------------------------------------------------------------*/
#ifndef gasParticleForce_H
#define gasParticleForce_H

#include "particleForce.H"
#include "dragModel.H"

namespace Foam
{

class gasParticleForce
:
    public dem::particleForce
{
    const dragModel& drag_;
    const scalar rho_;
    const scalar mu_;
    const vector g_;
    const dem::particleField<vector>& gasU_;
    const dem::particleField<vector>& gasGradP_;
    const dem::particleField<scalar>& gasAlpha_;
    const dem::particleField<scalar>& gasY_;
    dem::particleField<scalar>& gasK_;
    dem::particleField<vector>& gasSu_;

    //- K once per fluid step (gasK, set by the coupling), not per DEM step
    const bool frozen_;

    //- Calls of freeze(): the frozen contribution's state
    label nFreeze_;
    const dem::particleField<label>& cell_;

    //- CPU seconds in addCoupled (profiling, off by default)
    bool profile_;
    mutable scalar cpu_;

public:

    //- Construct on the store's gas fields (declared by the coupling)
    gasParticleForce
    (
        const dragModel& drag,
        const scalar rho,
        const scalar mu,
        const vector& g,
        dem::particleStore& p,
        const bool frozen
    );

    dem::forceSuSp calcCoupled
    (
        const dem::particleStore& p,
        const label i
    ) const override;

    void addCoupled
    (
        const dem::particleStore& p,
        vector* Su,
        scalar* Sp
    ) const override;

    //- Once per fluid step, after the gas fields (and, fluidStep, gasK):
    //- S_u = K u + F_p (fluidStep) or F_p (demStep) of every owned
    //- particle, zero outside the mesh
    void freeze(const dem::particleStore& p);

    //- Whether K is frozen over the fluid step
    bool frozen() const { return frozen_; }

    //- fluidStep: the number of freeze() calls (S_u = gasSu, S_p = gasK
    //- change only there); demStep: -1 (K follows the slip)
    label frozenState() const override { return frozen_ ? nFreeze_ : -1; }

    //- Accumulate the CPU time of addCoupled (on), or stop
    void profile(const bool on = true) { profile_ = on; }

    //- CPU seconds of this thread in addCoupled since the last reset
    scalar cpuTime() const { return cpu_; }

    void resetCpuTime() { cpu_ = 0; }
};

} // End namespace Foam

#endif
