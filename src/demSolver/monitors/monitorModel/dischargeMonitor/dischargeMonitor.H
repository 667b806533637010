/*---------------------------------------------------------------------------*\
Class
    Foam::dem::dischargeMonitor

Description
    Mass ledger and discharge monitor. Every writeInterval it checks that
    \f$ M_{inserted,p} = M_{domain,p} + M_{removed,p} \f$ holds exactly
    (counts and fixed-point masses, see massLedger; FatalError if not) and
    appends to <outputDir>/discharge.dat a line

        time, removed (discharged) mass per phase [kg], total removed [kg],
        mass in the domain per phase [kg]

    and rewrites <outputDir>/segregation.dat with the segregation curve of
    the stream discharged since startTime (the gate opening). The
    "initial packing" is the content of the domain at the first step
    ending at or after startTime: mass \f$ M_0 \f$ and fines mass
    \f$ M_{0,f} \f$. The discharged stream (in discharge order) is cut
    into K equal-mass samples of mass \f$ M_s = M_d/K \f$ (\f$ M_d \f$ the
    mass discharged so far); a particle belongs to sample
    \f$ j = \min(K-1, \lfloor (c_{k-1} + m_k/2)/M_s \rfloor) \f$, with
    \f$ c_{k-1} \f$ the mass discharged before it. For each non-empty
    sample j, with mass \f$ m_j \f$ and fines mass \f$ f_j \f$:
    \f[
        \gamma_f^N = \frac{f_j/m_j}{M_{0,f}/M_0}, \qquad
        \bar\gamma = \frac{\sum_{i \le j} m_i}{M_0}
    \f]
    Columns of segregation.dat: gamma_bar, gamma_f^N, sample mass [kg].

Usage
    \table
        Property      | Description                        | Required | Default
        type          | discharge                          | yes      |
        fines         | name of the fines phase            | yes      |
        nSamples      | number of samples K, >= 1          | no       | 20
        startTime     | time the outlet opens [s]          | no       | first step
        startWith     | a wall: start when it goes (a gate's activeUntil or openWhen); excludes startTime | no | -
        writeInterval | time between writes [s], >= 0 (0: every step) | no | 0.01
    \endtable
    Example:
    \verbatim
    monitors
    {
        discharge
        {
            type          discharge;
            fines         fines;
            nSamples      20;
            startTime     0.5;
            writeInterval 0.01;
        }
    }
    \endverbatim

SourceFiles
    dischargeMonitor.C
\*---------------------------------------------------------------------------*/
#ifndef dem_dischargeMonitor_H
#define dem_dischargeMonitor_H

#include "monitorModel.H"
#include "OFstream.H"

namespace Foam
{
namespace dem
{

class dischargeMonitor
:
    public monitorModel
{
public:

    //- A point of the segregation curve
    struct samplePoint
    {
        scalar gammaBar;
        scalar gammaF;
        scalar mass;
    };

private:

    label fines_;
    label nSamples_;
    scalar startTime_;
    //- The wall whose removal starts the record (-1: startTime)
    label startWith_;
    scalar writeInterval_;
    scalar lastWrite_;

    //- Initial packing: started, total and fines mass [kg]
    bool started_;
    scalar M0_;
    scalar M0fines_;

    //- First discharge event after the start
    size_t firstEvent_;

    autoPtr<OFstream> dischargeFile_;

    void write(const demCloud& cloud);
    void writeSegregation() const;

public:

    TypeName("discharge");

    //- Construct from dictionary
    dischargeMonitor
    (
        const word& name,
        const dictionary& dict,
        const demCloud& cloud,
        const fileName& outputDir,
        const std::shared_ptr<massLedger>& ledger
    );

    //- Segregation curve of events[first..] (see Description)
    static std::vector<samplePoint> segregationCurve
    (
        const std::vector<massLedger::event>& events,
        const size_t first,
        const label finesPhase,
        const scalar M0,
        const scalar M0fines,
        const label K
    );

    //- Current segregation curve (empty before startTime)
    std::vector<samplePoint> segregation() const;

    bool started() const { return started_; }

    //- The opening state (restart): started, initial masses, first event
    void writeState(dictionary& dict) const override;
    void readState(const dictionary& dict) override;
    scalar initialMass() const { return M0_; }

    virtual void postStep(demCloud& cloud);
};

} // End namespace dem
} // End namespace Foam

#endif
