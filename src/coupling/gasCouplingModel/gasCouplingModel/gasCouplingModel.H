/*---------------------------------------------------------------------------*\
Class
    Foam::gasCouplingModel

Description
    How the DEM cloud and the gas exchange momentum within one fluid time
    step (keyword gasCoupling of demProperties). A model advances the
    cloud, by sub-cycling its DEM steps, and the gas if there is one, from
    the current time to the end of the fluid step.

    Available: none (granular flow, no fluid solved: the mesh serves as
    domain, patch source and output frame, at no cost); oneWay and twoWay
    (a gas solved by the volume-averaged Navier-Stokes equations, see
    vansCoupling).

SourceFiles
    gasCouplingModel.C
    gasCouplingModelNew.C
\*---------------------------------------------------------------------------*/
#ifndef gasCouplingModel_H
#define gasCouplingModel_H

#include "demCloud.H"
#include "fvMesh.H"
#include "Time.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class gasCouplingModel
{
protected:

    const fvMesh& mesh_;
    dem::demCloud& cloud_;

public:

    TypeName("gasCouplingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        gasCouplingModel,
        dictionary,
        (
            const dictionary& dict,
            const fvMesh& mesh,
            dem::demCloud& cloud
        ),
        (dict, mesh, cloud)
    );

    gasCouplingModel(const fvMesh& mesh, dem::demCloud& cloud);

    //- Select by demProperties' gasCoupling (default none)
    static autoPtr<gasCouplingModel> New
    (
        const dictionary& demDict,
        const fvMesh& mesh,
        dem::demCloud& cloud
    );

    virtual ~gasCouplingModel() = default;

    //- Advance cloud (and gas) to tEnd; returns the DEM steps taken
    virtual label evolve(const scalar tEnd) = 0;

    //- Adjust the fluid step before it is taken (Courant limit of a gas);
    //- a granular run keeps controlDict's deltaT
    virtual void setDeltaT(Time& runTime) const {}

    //- Whether evolve() ends with every particle located at its final
    //- position (particleLocator's particle field "cell"), so that the
    //- solver's check for lost particles need not locate them again
    virtual bool locatesParticles() const { return false; }
};

} // End namespace Foam

#endif
