/*---------------------------------------------------------------------------*\
Description
    Checks an STL file before OpenFOAM's reader sees it, so that a garbage
    or truncated file is an error naming the file and its owner (a wall or
    a region), not a failure inside the reader or a crash:

    - binary: at least 84 bytes; the triangle count of bytes 80-83 must be
      > 0 and match the size (84 + 50 n bytes); every coordinate finite;
    - ASCII (starts with "solid" and is not a consistent binary file): text
      only (no NUL or control bytes), with at least one "facet".
\*---------------------------------------------------------------------------*/
#ifndef stlCheck_H
#define stlCheck_H

#include "dictionary.H"
#include "error.H"
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace Foam
{
namespace dem
{

//- FatalIOError (naming file and owner) unless file is a readable STL
inline void checkStlFile
(
    const fileName& file,
    const dictionary& dict,
    const std::string& owner
)
{
    std::ifstream in(file, std::ios::binary);
    const std::string b((std::istreambuf_iterator<char>(in)), {});
    std::string why;
    const size_t n = b.size();
    std::uint32_t nTri = 0;
    if (n >= 84) std::memcpy(&nTri, b.data() + 80, 4);
    const bool binarySize = n >= 84 && n == 84 + 50*std::uint64_t(nTri);
    const size_t start = b.find_first_not_of(" \t\r\n");
    const bool solid = start != std::string::npos && b.compare(start, 5, "solid") == 0;
    if (solid && !binarySize)
    {
        for (const char c : b)
        {
            const unsigned char u = static_cast<unsigned char>(c);
            if (u < 32 && c != '\n' && c != '\r' && c != '\t')
            {
                why = "it starts with 'solid' (ASCII) but holds binary bytes";
                break;
            }
        }
        if (why.empty() && b.find("facet") == std::string::npos)
        {
            why = "ASCII STL without any facet";
        }
    }
    else if (n < 84)
    {
        why = "too short for a binary STL (" + std::to_string(n) + " bytes)";
    }
    else if (nTri == 0)
    {
        why = "binary STL with no triangles";
    }
    else if (!binarySize)
    {
        why = "binary STL header declares " + std::to_string(nTri)
            + " triangles (" + std::to_string(84 + 50*std::uint64_t(nTri))
            + " bytes), the file has " + std::to_string(n) + " bytes"
            + " (truncated, or not an STL file)";
    }
    else
    {
        for (std::uint32_t t = 0; t < nTri && why.empty(); ++t)
        {
            for (int k = 3; k < 12; ++k)
            {
                float v;
                std::memcpy(&v, b.data() + 84 + 50*size_t(t) + 4*k, 4);
                if (!std::isfinite(v) || std::abs(v) > 1e10f)
                {
                    why = "binary STL triangle " + std::to_string(t)
                        + " has a non-finite or absurd coordinate";
                    break;
                }
            }
        }
    }
    if (!why.empty())
    {
        FatalIOErrorInFunction(dict)
            << owner.c_str() << ": surface file " << file << " is not a "
            << "valid STL file: " << why.c_str() << exit(FatalIOError);
    }
}

} // End namespace dem
} // End namespace Foam

#endif
