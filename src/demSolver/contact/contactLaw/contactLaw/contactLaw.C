#include "contactLaw.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(contactLaw, 0);
    defineRunTimeSelectionTable(contactLaw, dictionary);
}
}

Foam::dem::contactLaw::contactLaw(const dictionary& coeffs)
:
    coeffs_(coeffs)
{}
