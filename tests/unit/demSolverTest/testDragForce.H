// A drag force for the engine tests: a sphere in a uniform fluid of
// velocity Uf, viscosity mu and density rho, with Schiller and Naumann's
// correction (nonlinear in the particle velocity):
//   F = K (Uf - U),  K = 3 pi mu d (1 + 0.15 Re^0.687),
//   Re = rho |Uf - U| d / mu
// Selectable as testDrag { Uf (..); mu ..; rho ..; } in particleForces
// (rho 0: Stokes drag, linear).
#ifndef testDragForce_H
#define testDragForce_H

#include "particleForce.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace dem
{

class testDrag
:
    public particleForce
{
    const vector Uf_;
    const scalar mu_;
    const scalar rho_;

public:

    TypeName("testDrag");

    testDrag(const word& name, const dictionary& dict, const vector&)
    :
        particleForce(name),
        Uf_(dict.get<vector>("Uf")),
        mu_(dict.get<scalar>("mu")),
        rho_(dict.get<scalar>("rho"))
    {}

    scalar K(const scalar d, const vector& U) const
    {
        const scalar Re = rho_*mag(Uf_ - U)*d/mu_;
        return 3*constant::mathematical::pi*mu_*d*(1 + 0.15*std::pow(Re, 0.687));
    }

    forceSuSp calcCoupled(const particleStore& p, const label i) const override
    {
        const scalar k = K(p.d()[i], p.U()[i]);
        return {k*Uf_, k};
    }
};

defineTypeNameAndDebug(testDrag, 0);
addToRunTimeSelectionTable(particleForce, testDrag, dictionary);

} // End namespace dem
} // End namespace Foam

#endif
