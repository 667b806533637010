/*---------------------------------------------------------------------------*\
Class
    Foam::dem::particleFieldBase
    Foam::dem::particleField<Type>

Description
    One per-particle field of the particleStore: a contiguous array with
    its declaration (name, kind, units, and the operations it takes part
    in). The store declares every field once and iterates over the
    declarations for adding, removing, reordering, ghost and migration
    buffers, checkpoints and output, as LAMMPS's atom styles do with their
    per-operation field lists.

    Flags (combine with |):
    \table
        Flag    | The field is
        output  | written to the lagrangian cloud and the VTK series
        restart | saved in the checkpoint and read back on restart
        ghost   | copied to the ghosts of neighbour processors every step
        migrate | sent with a particle that moves to another processor
    \endtable

\*---------------------------------------------------------------------------*/
#ifndef dem_particleField_H
#define dem_particleField_H

#include "vector.H"
#include "labelList.H"
#include <vector>
#include <string>
#include <cstdint>
#include <cstring>

namespace Foam
{
namespace dem
{

//- Element type of a field
enum class fieldKind { scalarKind, vectorKind, labelKind, idKind };

namespace fieldFlag
{
    static const unsigned output = 1;
    static const unsigned restart = 2;
    static const unsigned ghost = 4;
    static const unsigned migrate = 8;
    //- Sent to the ghosts at every step (position, velocities)
    static const unsigned refresh = 16;
}

//- The declaration of a field
struct fieldInfo
{
    std::string name;
    fieldKind kind;
    //- SI units as text (empty: dimensionless or an index)
    std::string units;
    unsigned flags;
    //- Value of a new entry (for vectors: every component)
    double defaultValue;

    bool has(const unsigned f) const { return (flags & f) == f; }
};


//- Kind of an element type
template<class Type> struct fieldKindOf;
template<> struct fieldKindOf<scalar>
{ static const fieldKind kind = fieldKind::scalarKind; static const int nCmpt = 1; };
template<> struct fieldKindOf<vector>
{ static const fieldKind kind = fieldKind::vectorKind; static const int nCmpt = 3; };
template<> struct fieldKindOf<label>
{ static const fieldKind kind = fieldKind::labelKind; static const int nCmpt = 1; };
template<> struct fieldKindOf<std::int64_t>
{ static const fieldKind kind = fieldKind::idKind; static const int nCmpt = 1; };


class particleFieldBase
{
    fieldInfo info_;

public:

    explicit particleFieldBase(const fieldInfo& info) : info_(info) {}
    virtual ~particleFieldBase() = default;

    const fieldInfo& info() const { return info_; }
    const std::string& name() const { return info_.name; }

    //- Components per element (1 or 3)
    virtual int nComponents() const = 0;
    //- Bytes per element
    virtual size_t elementSize() const = 0;
    virtual size_t size() const = 0;
    //- Elements allocated
    virtual size_t capacity() const = 0;

    //- Append one default element
    virtual void pushDefault() = 0;
    virtual void resize(const size_t n) = 0;
    virtual void reserve(const size_t n) = 0;
    //- Element to = element from
    virtual void copy(const label to, const label from) = 0;
    virtual void popBack() = 0;
    //- New element k is old element order[k]
    virtual void permute(const labelList& order) = 0;

    //- Raw bytes of element i appended to buf (ghost, migration buffers)
    void pack(const label i, std::vector<char>& buf) const
    {
        const char* p = static_cast<const char*>(raw()) + i*elementSize();
        buf.insert(buf.end(), p, p + elementSize());
    }
    //- Element i from the bytes at pos (advanced)
    void unpack(const label i, const char*& pos)
    {
        std::memcpy(static_cast<char*>(raw()) + i*elementSize(), pos, elementSize());
        pos += elementSize();
    }

    //- Element to = element from of a field of the same kind
    void copyElement
    (
        const label to,
        const particleFieldBase& src,
        const label from
    )
    {
        std::memcpy
        (
            static_cast<char*>(raw()) + to*elementSize(),
            static_cast<const char*>(src.raw()) + from*elementSize(),
            elementSize()
        );
    }

    //- Component c of element i as a double (ids below 2^53 exactly)
    virtual double component(const label i, const int c) const = 0;
    //- Set component c of element i from a double
    virtual void setComponent(const label i, const int c, const double v) = 0;

    //- Contiguous data
    virtual void* raw() = 0;
    virtual const void* raw() const = 0;
};


template<class Type>
class particleField
:
    public particleFieldBase
{
    std::vector<Type> v_;

public:

    explicit particleField(const fieldInfo& info) : particleFieldBase(info) {}

    std::vector<Type>& values() { return v_; }
    const std::vector<Type>& values() const { return v_; }
    Type* data() { return v_.data(); }
    const Type* data() const { return v_.data(); }

    int nComponents() const override { return fieldKindOf<Type>::nCmpt; }
    size_t elementSize() const override { return sizeof(Type); }
    size_t size() const override { return v_.size(); }
    size_t capacity() const override { return v_.capacity(); }

    void pushDefault() override { v_.push_back(defaultElement()); }
    void resize(const size_t n) override { v_.resize(n, defaultElement()); }
    void reserve(const size_t n) override { v_.reserve(n); }
    void copy(const label to, const label from) override { v_[to] = v_[from]; }
    void popBack() override { v_.pop_back(); }
    void permute(const labelList& order) override
    {
        std::vector<Type> b(v_.size());
        for (label k = 0; k < order.size(); ++k) b[k] = v_[order[k]];
        v_.swap(b);
    }

    double component(const label i, const int c) const override;
    void setComponent(const label i, const int c, const double v) override;

    void* raw() override { return v_.data(); }
    const void* raw() const override { return v_.data(); }

    Type defaultElement() const;
};


template<> inline vector particleField<vector>::defaultElement() const
{
    const scalar v = info().defaultValue;
    return vector(v, v, v);
}
template<class Type> inline Type particleField<Type>::defaultElement() const
{
    return Type(info().defaultValue);
}

template<> inline double particleField<vector>::component(const label i, const int c) const
{
    return v_[i][c];
}
template<class Type> inline double particleField<Type>::component(const label i, const int) const
{
    return double(v_[i]);
}

template<> inline void particleField<vector>::setComponent(const label i, const int c, const double v)
{
    v_[i][c] = v;
}
template<class Type> inline void particleField<Type>::setComponent(const label i, const int, const double v)
{
    v_[i] = Type(v);
}

} // End namespace dem
} // End namespace Foam

#endif
