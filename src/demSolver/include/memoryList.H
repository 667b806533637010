/*---------------------------------------------------------------------------*\
Typedef
    Foam::dem::memoryList

Description
    Bytes held by named structures of the engine, from their containers'
    capacities (not the allocator's overhead): the per-structure memory
    figures of demCloud::memoryUsage().
\*---------------------------------------------------------------------------*/
#ifndef dem_memoryList_H
#define dem_memoryList_H

#include <string>
#include <utility>
#include <vector>

namespace Foam
{
namespace dem
{

typedef std::vector<std::pair<std::string, size_t>> memoryList;

//- Bytes of a vector's capacity
template<class T>
inline size_t capacityBytes(const std::vector<T>& v)
{
    return v.capacity()*sizeof(T);
}

} // End namespace dem
} // End namespace Foam

#endif
