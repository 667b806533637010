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
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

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

//- A whole number in [minVal, maxVal] (a count: 2.5 is an error, not 2),
//  with a default when the keyword is absent
inline label readCountInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label minVal,
    const label maxVal
)
{
    if (!dict.found(key)) return deflt;
    const scalar v = readScalarInRange(dict, key, minVal, maxVal);
    if (v != std::floor(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " must be a whole number"
            << exit(FatalIOError);
    }
    return label(v);
}

//- Edit (Levenshtein) distance of a and b, ignoring case
inline label editDistance(const std::string& a, const std::string& b)
{
    std::vector<label> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = label(j);
    for (size_t i = 1; i <= a.size(); ++i)
    {
        label diag = row[0];
        row[0] = label(i);
        for (size_t j = 1; j <= b.size(); ++j)
        {
            const label up = row[j];
            const bool same =
                std::tolower(static_cast<unsigned char>(a[i - 1]))
             == std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

//- The entry of known nearest to key (edit distance)
inline word nearestKeyword(const word& key, const wordList& known)
{
    word best;
    label bestD = labelMax;
    for (const word& k : known)
    {
        const label d = editDistance(key, k);
        if (d < bestD) { bestD = d; best = k; }
    }
    return best;
}

//- FatalIOError for the first entry of dict whose keyword is not in known
//  (nor in allowed, extra names that are not suggested): names the entry,
//  the dictionary (file and line) and the nearest known keyword
inline void checkKeywords
(
    const dictionary& dict,
    const wordList& known,
    const wordList& allowed = wordList()
)
{
    for (const entry& e : dict)
    {
        const word& k = e.keyword();
        if (known.found(k) || allowed.found(k) || k == "FoamFile") continue;
        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << k << "' in " << dict.name()
            << " (did you mean '" << nearestKeyword(k, known) << "'?)" << nl
            << "    Known entries: " << known << exit(FatalIOError);
    }
}

//- A large number used as "no upper bound"
constexpr scalar unbounded = 1e300;

} // End namespace dem
} // End namespace Foam

#endif
