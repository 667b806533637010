/*---------------------------------------------------------------------------*\
Description
    Range-checked dictionary reads shared by every dpmFoam class.
    A value outside its range is a FatalIOError naming the keyword, the
    dictionary (file and line) and the allowed range.
\*---------------------------------------------------------------------------*/
#ifndef demDictRead_H
#define demDictRead_H

#include "dictionary.H"
#include "error.H"

namespace Foam
{
namespace dem
{

//- Read a scalar in [minVal, maxVal] (inclusive unless open bounds asked)
inline scalar readScalarInRange
(
    const dictionary& dict,
    const word& key,
    const scalar minVal,
    const scalar maxVal,
    const bool openMin = false,
    const bool openMax = false
)
{
    const scalar v = dict.get<scalar>(key);
    const bool bad =
        (openMin ? v <= minVal : v < minVal)
     || (openMax ? v >= maxVal : v > maxVal);
    if (bad)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " out of range "
            << (openMin ? "(" : "[") << minVal << ", " << maxVal
            << (openMax ? ")" : "]") << exit(FatalIOError);
    }
    return v;
}

//- As readScalarInRange, with a default when the keyword is absent
inline scalar readScalarInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar minVal,
    const scalar maxVal,
    const bool openMin = false,
    const bool openMax = false
)
{
    if (!dict.found(key))
    {
        return deflt;
    }
    return readScalarInRange(dict, key, minVal, maxVal, openMin, openMax);
}

//- A large number used as "no upper bound"
constexpr scalar unbounded = 1e300;

} // End namespace dem
} // End namespace Foam

#endif
