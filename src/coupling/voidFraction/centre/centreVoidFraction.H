/*---------------------------------------------------------------------------*\
Class
    Foam::centreVoidFraction

Description
    Particle-centred void fraction (CFDEM's centreVoidFraction, Lethe's
    PCM without smoothing, MFIX-DEM's default): the whole volume of a
    particle, and any quantity spread with it, goes to the cell that
    contains its centre (w_ik = 1 for that cell).

    Cheapest model, accurate when the cells are several particle diameters
    wide. When a particle is larger than its cell (criterion d^3 > V_cell,
    i.e. the diameter exceeds the edge of a cube of the cell's volume) the
    solid fraction of that cell can exceed 1: a warning, once, names the
    models for that case (divided, kernel) and the number of such
    particles.

Usage
    \verbatim
    voidFraction
    {
        type    centre;     // no further entries
    }
    \endverbatim

SourceFiles
    centreVoidFraction.C
\*---------------------------------------------------------------------------*/
#ifndef centreVoidFraction_H
#define centreVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{

class centreVoidFraction
:
    public voidFractionModel
{
    //- Particles larger than their cell at the last weights()
    label nLarge_;

    //- Warned already
    bool warned_;

    void beginWeights() override { nLarge_ = 0; }
    void addParticle(const point& x, const scalar d, const label celli) override;
    void endWeights() override;

public:

    TypeName("centre");

    centreVoidFraction
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const particleLocator& locator
    );

    //- Particles with d^3 > cell volume at the last weights()
    label nLarge() const { return nLarge_; }
};

} // End namespace Foam

#endif
