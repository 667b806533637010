#include "lagrangianCloudWriter.H"
#include "IOField.H"
#include "cloud.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

template<class Type>
void writeCloudField
(
    const Foam::IOobject& io,
    Foam::List<Type>& values
)
{
    Foam::IOField<Type> f(io);
    f.transfer(values);
    f.write();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lagrangianCloudWriter::lagrangianCloudWriter
(
    const particleLocator& locator,
    const word& cloudName
)
:
    locator_(locator),
    cloudName_(cloudName)
{}


Foam::lagrangianCloudWriter::lagrangianCloudWriter
(
    const particleLocator& locator,
    const dictionary& dict
)
:
    locator_(locator),
    cloudName_(dict.lookupOrDefault<word>("cloudName", "demCloud"))
{
    if (cloudName_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "empty cloudName" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::lagrangianCloudWriter::write
(
    const dem::particleStore& p,
    const labelUList& cells
) const
{
    const label n = p.nOwned();
    if (cells.size() < n)
    {
        FatalErrorInFunction
            << "cells for " << cells.size() << " particles, store has "
            << n << " owned particles" << exit(FatalError);
    }

    const polyMesh& mesh = locator_.mesh();
    const word timeName(mesh.time().timeName());
    const fileName local(cloud::prefix/cloudName_);

    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, timeName, local, mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };

    labelList posCell(n);
    labelList inMesh(n);
    for (label i = 0; i < n; ++i)
    {
        inMesh[i] = (cells[i] >= 0);
        posCell[i] =
            (cells[i] >= 0 ? cells[i] : locator_.nearestCell(p.x()[i]));
    }

    cloudPositions(io("positions"), p.x(), posCell.cdata(), n).write();

    List<scalar> s(n);
    for (label i = 0; i < n; ++i) { s[i] = p.d()[i]; }
    writeCloudField(io("d"), s);

    s.setSize(n);
    for (label i = 0; i < n; ++i) { s[i] = p.m()[i]; }
    writeCloudField(io("mass"), s);

    s.setSize(n);
    for (label i = 0; i < n; ++i) { s[i] = mag(p.U()[i]); }
    writeCloudField(io("speed"), s);

    List<vector> v(n);
    for (label i = 0; i < n; ++i) { v[i] = p.U()[i]; }
    writeCloudField(io("U"), v);

    v.setSize(n);
    for (label i = 0; i < n; ++i) { v[i] = p.omega()[i]; }
    writeCloudField(io("omega"), v);

    labelList l(n);
    for (label i = 0; i < n; ++i) { l[i] = p.phase()[i]; }
    writeCloudField(io("phase"), l);

    l.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        if (p.id()[i] < 0 || p.id()[i] > labelMax)
        {
            FatalErrorInFunction
                << "particle id " << p.id()[i]
                << " does not fit a label: use 64-bit labels"
                << exit(FatalError);
        }
        l[i] = label(p.id()[i]);
    }
    writeCloudField(io("id"), l);

    writeCloudField(io("inMesh"), inMesh);

    return io("positions").path();
}


// ************************************************************************* //
