#include "error.H"

template<class Type>
Foam::dem::particleField<Type>& Foam::dem::particleStore::addField
(
    const std::string& name,
    const std::string& units,
    const unsigned flags,
    const double defaultValue
)
{
    if (findField(name))
    {
        FatalErrorInFunction
            << "Particle field " << name.c_str() << " is already declared"
            << abort(FatalError);
    }
    auto* f = new particleField<Type>
    (
        fieldInfo{name, fieldKindOf<Type>::kind, units, flags, defaultValue}
    );
    fields_.emplace_back(f);
    f->resize(fields_.size() > 1 ? fields_.front()->size() : 0);
    return *f;
}


template<class Type>
Foam::dem::particleField<Type>& Foam::dem::particleStore::field
(
    const std::string& name
)
{
    particleFieldBase* f = findField(name);
    auto* typed = dynamic_cast<particleField<Type>*>(f);
    if (!typed)
    {
        FatalErrorInFunction
            << "No particle field " << name.c_str() << " of this type"
            << abort(FatalError);
    }
    return *typed;
}
