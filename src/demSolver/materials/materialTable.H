/*---------------------------------------------------------------------------*\
Class
    Foam::dem::materialTable

Description
    The solid phases and wall materials, and the contact coefficients of
    every pair of them.

    Each solid phase has a density and contact properties; each wall
    material has contact properties only. Material index i < nPhases() is
    phase i; wall material w has index nPhases() + w.

    Mixing rules for a pair (a, b), unless overridden:
    \f[
        k_{n,ab} = \frac{2 k_{n,a} k_{n,b}}{k_{n,a} + k_{n,b}}, \quad
        k_{t,ab} = \frac{2 k_{t,a} k_{t,b}}{k_{t,a} + k_{t,b}}
    \f]
    (springs in series, scaled so that equal materials give their own k),
    with \f$ k_t = \f$ ktRatio \f$ k_n \f$ (default 2/7, MFIX-DEM) where kt
    is not given;
    \f[
        \frac{1}{E^*} = \frac{1-\nu_a^2}{E_a} + \frac{1-\nu_b^2}{E_b}, \quad
        \frac{1}{G^*} = \frac{2(2-\nu_a)(1+\nu_a)}{E_a}
                      + \frac{2(2-\nu_b)(1+\nu_b)}{E_b}
    \f]
    \f$ e_{ab} = \sqrt{e_a e_b} \f$ and arithmetic means of the sliding and
    rolling friction coefficients. Effective radius and mass of a contact
    are per particle: \f$ R^* = r_i r_j/(r_i+r_j) \f$,
    \f$ m^* = m_i m_j/(m_i+m_j) \f$; for a wall \f$ R^* = r_i, m^* = m_i \f$.

Usage
    In constant/demProperties:
    \verbatim
    phases
    {
        glass                        // phase name
        {
            density         2500;    // [kg/m^3], [1e-3, 1e5], required
            kn              250;     // [N/m], (0, 1e12], linear law
            kt              71.4;    // [N/m], (0, 1e12], optional (ktRatio*kn)
            ktRatio         0.2857;  // [1e-3, 10], optional (2/7)
            youngsModulus   5e6;     // [Pa], [1e3, 1e13], Hertz law
            poissonsRatio   0.3;     // [-], (-1, 0.5), Hertz law
            restitution     0.9;     // (0, 1], required
            friction        0.5;     // [0, 10], required
            rollingFriction 0;       // [0, 10], optional (0)
            sizeDistribution { type normal; ... }   // see psdModels
        }
    }
    wallMaterials
    {
        steel { kn 250; restitution 0.9; friction 0.5; }
    }
    interactions                     // optional explicit pair values
    {
        glass-steel { restitution 0.8; friction 0.3; }
    }
    \endverbatim
    Any other entry in a phase or wall material is an error naming the
    nearest known keyword (a misspelt ktRatio is not silently ignored).
    Pair overrides accept kn, kt, restitution, friction, rollingFriction,
    effectiveYoungsModulus, effectiveShearModulus. An override of kn
    without kt scales the pair's kt by the same factor.

SourceFiles
    materialTable.C
\*---------------------------------------------------------------------------*/
#ifndef dem_materialTable_H
#define dem_materialTable_H

#include "dictionary.H"
#include "pairCoeffs.H"
#include "wordList.H"
#include "scalarList.H"
#include "PtrList.H"
#include <vector>

namespace Foam
{
namespace dem
{

class contactLaw;

class materialTable
{
    wordList names_;
    label nPhases_;
    std::vector<scalar> density_;
    PtrList<dictionary> dicts_;
    std::vector<pairCoeffs> pairs_;

    void readMaterial(const word& name, const dictionary& d, bool isPhase);
    pairCoeffs mix(const label a, const label b) const;
    void applyOverride(pairCoeffs& c, const dictionary& d) const;

public:

    //- Construct from demProperties; the law derives its damping
    materialTable(const dictionary& dict, const contactLaw& law);

    label nPhases() const { return nPhases_; }
    label nMaterials() const { return names_.size(); }
    const wordList& names() const { return names_; }
    const word& name(const label i) const { return names_[i]; }
    scalar density(const label phase) const { return density_[phase]; }
    //- Density of every phase, in phase order [kg/m^3]
    scalarList densities() const
    {
        return scalarList(density_.begin(), density_.end());
    }
    const dictionary& materialDict(const label i) const { return dicts_[i]; }

    //- Index of a phase or wall material by name (FatalIOError if unknown)
    label index(const word& name, const dictionary& context) const;

    //- Coefficients of a pair of materials
    const pairCoeffs& pair(const label a, const label b) const
    {
        return pairs_[a*names_.size() + b];
    }
};

} // End namespace dem
} // End namespace Foam

#endif
