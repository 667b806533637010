/*---------------------------------------------------------------------------*\
Class
    Foam::dem::discPatch

Description
    Circular inflow patch of centre \f$ c \f$ [m], normal \f$ n \f$ and
    radius \f$ R \f$ [m]; area \f$ A = \pi R^2 \f$. Random points are
    \f$ c + R\sqrt{u}(\cos\theta\, e_1 + \sin\theta\, e_2) \f$,
    \f$ \theta = 2\pi v \f$, with \f$ u, v \f$ uniform in [0, 1) and
    \f$ e_1, e_2 \f$ orthonormal tangents.

Usage
    \table
        Property | Description                          | Required | Default
        type     | disc                                 | yes      |
        centre   | centre [m]                           | yes      |
        normal   | normal (normalised), non-zero        | yes      |
        radius   | radius [m], > 0                      | yes      |
    \endtable
    Example:
    \verbatim
    patch { type disc; centre (0 0 0.3); normal (0 0 1); radius 0.02; }
    \endverbatim

SourceFiles
    discPatch.C
\*---------------------------------------------------------------------------*/
#ifndef dem_discPatch_H
#define dem_discPatch_H

#include "inflowPatch.H"

namespace Foam
{
namespace dem
{

class discPatch
:
    public inflowPatch
{
    point centre_;
    vector normal_;
    scalar radius_;

    //- Orthonormal tangents
    vector e1_;
    vector e2_;

public:

    TypeName("disc");

    //- Construct from dictionary
    explicit discPatch(const dictionary& dict);

    virtual point centre() const { return centre_; }
    virtual vector normal() const { return normal_; }
    virtual scalar area() const;
    virtual boundBox bounds() const;
    virtual point randomPoint(std::mt19937_64& gen) const;
};

} // End namespace dem
} // End namespace Foam

#endif
