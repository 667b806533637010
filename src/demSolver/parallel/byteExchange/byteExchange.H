/*---------------------------------------------------------------------------*\
Namespace
    Foam::dem::byteExchange

Description
    Raw byte buffers between processors (OpenFOAM Pstream, non-blocking
    buffers): the particle fields travel as the particleStore packs them,
    and small records (ledger entries) as their bytes. All processors of
    a run are the same build, so the layout is the same everywhere.

SourceFiles
    byteExchange.C
\*---------------------------------------------------------------------------*/
#ifndef dem_byteExchange_H
#define dem_byteExchange_H

#include "PstreamBuffers.H"
#include <vector>
#include <cstring>

namespace Foam
{
namespace dem
{
namespace byteExchange
{

//- Send out[q] to processor q (empty: nothing) and return what each
//- processor sent here, in[q] (collective)
std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& out);

//- Every processor's buffer, on every processor, in processor order
std::vector<std::vector<char>> allGather(const std::vector<char>& mine);

//- Append the bytes of a trivially copyable value
template<class T>
inline void append(std::vector<char>& buf, const T& v)
{
    const char* c = reinterpret_cast<const char*>(&v);
    buf.insert(buf.end(), c, c + sizeof(T));
}

//- Read a value and advance pos
template<class T>
inline T take(const char*& pos)
{
    T v;
    std::memcpy(&v, pos, sizeof(T));
    pos += sizeof(T);
    return v;
}

} // End namespace byteExchange
} // End namespace dem
} // End namespace Foam

#endif
