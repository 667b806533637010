/*---------------------------------------------------------------------------*\
Class
    Foam::dem::contactLaw

Description
    Base class of the normal contact laws (run-time selectable by the
    keyword contactModel of demProperties). A law gives the normal force
    magnitude of a contact, including damping, and the stiffness and damping
    that the shared tangential spring (tangentialSpring) uses. The same law
    serves particle-particle and particle-wall contacts.

    Normal damping is derived from the pair's restitution in prepare(), so
    that every contact rebounds with exactly the requested e whatever the
    effective mass. The damped force is not clipped at zero: clipping
    would change e (the MFIX-DEM convention).

SourceFiles
    contactLaw.C
    contactLawNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_contactLaw_H
#define dem_contactLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contactGeometry.H"
#include "pairCoeffs.H"

namespace Foam
{
namespace dem
{

//- What a law returns for one contact
struct normalResult
{
    //- Normal force magnitude [N], > 0 repulsive
    scalar fn;
    //- Elastic part of fn [N] (for the Coulomb limit and rolling torque)
    scalar fnElastic;
    //- Tangential stiffness [N/m]
    scalar kt;
    //- Tangential damping coefficient [kg/s]
    scalar etaT;
};


class contactLaw
{
protected:

    const dictionary coeffs_;

public:

    TypeName("contactLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactLaw,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    //- Construct from the law's coefficient dictionary
    explicit contactLaw(const dictionary& coeffs);

    //- Select by demProperties' contactModel; coefficients in
    //- <contactModel>Coeffs (optional)
    static autoPtr<contactLaw> New(const dictionary& demDict);

    virtual ~contactLaw() = default;

    //- Check the materials' entries and derive the pair's damping
    virtual void prepare
    (
        pairCoeffs& c,
        const dictionary& matA,
        const dictionary& matB
    ) const = 0;

    //- Normal force and tangential coefficients of a contact (delta > 0)
    virtual normalResult evaluate
    (
        const contactGeometry& g,
        const pairCoeffs& c
    ) const = 0;

    //- Duration of a collision used to choose the DEM time step [s]
    virtual scalar collisionTime
    (
        const scalar mEff,
        const scalar rEff,
        const pairCoeffs& c
    ) const = 0;

    //- Elastic energy stored in the normal spring at overlap delta [J]
    virtual scalar elasticEnergy
    (
        const scalar delta,
        const scalar rEff,
        const pairCoeffs& c
    ) const = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
