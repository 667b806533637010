#include "linearSpringDashpot.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(linearSpringDashpot, 0);
    addToRunTimeSelectionTable(contactLaw, linearSpringDashpot, dictionary);
}
}

Foam::dem::linearSpringDashpot::linearSpringDashpot(const dictionary& coeffs)
:
    contactLaw(coeffs),
    etaTRatio_
    (
        readScalarInRangeOrDefault(coeffs, "tangentialDampingRatio", 0.5, 0, 1)
    )
{}


Foam::scalar Foam::dem::linearSpringDashpot::dampingRatio(const scalar e)
{
    if (e >= 1)
    {
        return 0;
    }
    const scalar le = std::log(e);
    return -le/std::sqrt(sqr(constant::mathematical::pi) + le*le);
}


void Foam::dem::linearSpringDashpot::prepare
(
    pairCoeffs& c,
    const dictionary& matA,
    const dictionary& matB
) const
{
    if (c.kn <= 0 || c.kt <= 0)
    {
        const dictionary& d = matA.found("kn") ? matB : matA;
        FatalIOErrorInFunction(d)
            << "linearSpringDashpot needs a positive 'kn' [N/m] in every "
            << "material (missing in " << d.name() << ")" << exit(FatalIOError);
    }
    c.damping = dampingRatio(c.e);
    c.etaTRatio = etaTRatio_;
}


Foam::scalar Foam::dem::linearSpringDashpot::collisionTime
(
    const scalar mEff,
    const scalar rEff,
    const pairCoeffs& c
) const
{
    return constant::mathematical::pi*std::sqrt(mEff/c.kn);
}
