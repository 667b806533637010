/*---------------------------------------------------------------------------*\
Class
    Foam::dem::bedMonitor

Description
    Height statistics of a bed (a fluidised bed's expansion and its
    segregation). Every writeInterval it appends to <outputDir>/bed.dat

        time, bed height [m], mean height of all particles [m],
        mean height of each phase [m]

    with the height h_i = (x_i - origin) & direction of the particle
    centres, the mean heights mass-weighted (the phase's centre of mass),
    and the bed height the mass quantile: the smallest h_k such that the
    particles with h_i <= h_k carry at least `fraction` of the mass. The
    segregation of a bidisperse bed is the ratio of two phases' mean
    heights (fines over coarse: above 1 when the fines float). A phase
    with no particle has mean height 0. Serial (the statistics of this
    processor's particles).

Usage
    \table
        Property      | Description                        | Required | Default
        type          | bed                                | yes      |
        origin        | height zero [m]                    | no       | (0 0 0)
        direction     | up, normalised (non-zero)          | no       | (0 0 1)
        fraction      | mass fraction below the bed height, (0, 1] | no | 0.95
        writeInterval | time between writes [s], >= 0 (0: every step) | no | 0.01
    \endtable
    Example:
    \verbatim
    monitors
    {
        bed { type bed; origin (0 0 0.006); fraction 0.95; writeInterval 0.005; }
    }
    \endverbatim

SourceFiles
    bedMonitor.C
\*---------------------------------------------------------------------------*/
#ifndef dem_bedMonitor_H
#define dem_bedMonitor_H

#include "monitorModel.H"
#include "OFstream.H"
#include "vector.H"
#include <vector>

namespace Foam
{
namespace dem
{

class bedMonitor
:
    public monitorModel
{
public:

    //- The statistics of one state
    struct statistics
    {
        scalar height;
        scalar meanHeight;
        std::vector<scalar> phaseMeanHeight;
    };

private:

    vector origin_;
    vector direction_;
    scalar fraction_;
    scalar writeInterval_;
    scalar lastWrite_;
    autoPtr<OFstream> file_;

public:

    TypeName("bed");

    //- Construct from dictionary
    bedMonitor
    (
        const word& name,
        const dictionary& dict,
        const demCloud& cloud,
        const fileName& outputDir,
        const std::shared_ptr<massLedger>& ledger
    );

    //- The statistics of n particles (see Description)
    static statistics compute
    (
        const label n,
        const vector* x,
        const scalar* m,
        const label* phase,
        const label nPhases,
        const vector& origin,
        const vector& direction,
        const scalar fraction
    );

    void writeState(dictionary& dict) const override;
    void readState(const dictionary& dict) override;

    virtual void postStep(demCloud& cloud);
};

} // End namespace dem
} // End namespace Foam

#endif
