/*---------------------------------------------------------------------------*\
Class
    Foam::dem::runMonitor

Description
    Log lines of a DEM run, one per report: simulated time, particles in
    the domain per phase, kinetic energy [J], largest overlap relative to
    the smaller diameter, DEM steps per second and particle-steps per
    second of wall-clock time, and the remaining wall time estimated from
    the rate since the run started.

SourceFiles
    runMonitor.C
\*---------------------------------------------------------------------------*/
#ifndef dem_runMonitor_H
#define dem_runMonitor_H

#include "demCloud.H"
#include "clockTime.H"

namespace Foam
{
namespace dem
{

class runMonitor
{
    const demCloud& cloud_;
    clockTime clock_;
    scalar startTime_;
    label startStep_;
    scalar lastWall_;
    label lastStep_;
    double particleSteps_;
    //- Migrations of all processors at the last report
    label lastMigrated_ = 0;
    double particleStepsLast_;

public:

    explicit runMonitor(const demCloud& cloud);

    //- Count the particle-steps of a step that had n particles
    void addSteps(const label nSteps, const label nParticles)
    {
        particleSteps_ += double(nSteps)*nParticles;
    }

    //- Print one report; endTime for the remaining-time estimate
    void report(Ostream& os, const scalar endTime);

    //- Particle-steps per second since the start
    scalar particleStepsPerSecond() const;
};

} // End namespace dem
} // End namespace Foam

#endif
