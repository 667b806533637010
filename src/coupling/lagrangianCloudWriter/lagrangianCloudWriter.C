#include "IOdictionary.H"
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

    // The cloud's uniform properties, as Cloud<> writes them: the geometry
    // tells OpenFOAM's readers (reconstructPar, the Cloud classes) to read
    // the legacy positions file
    {
        IOdictionary props
        (
            IOobject
            (
                "cloudProperties", timeName, "uniform"/local, mesh,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            )
        );
        props.add("geometry", word("positions"));
        dictionary count;
        count.add("particleCount", n);
        props.add(word("processor" + Foam::name(Pstream::myProcNo())), count);
        props.regIOobject::writeObject
        (
            IOstream::ASCII, IOstream::currentVersion,
            IOstream::UNCOMPRESSED, true
        );
    }

    // Every field declared for output, then the derived speed
    for (const dem::particleFieldBase* f : p.fields(dem::fieldFlag::output))
    {
        const word name(f->name());
        switch (f->info().kind)
        {
            case dem::fieldKind::scalarKind:
            {
                const scalar* v = static_cast<const scalar*>(f->raw());
                List<scalar> s(v, v + n);
                writeCloudField(io(name), s);
                break;
            }
            case dem::fieldKind::vectorKind:
            {
                const vector* v = static_cast<const vector*>(f->raw());
                List<vector> s(v, v + n);
                writeCloudField(io(name), s);
                break;
            }
            case dem::fieldKind::labelKind:
            {
                const label* v = static_cast<const label*>(f->raw());
                labelList s(v, v + n);
                writeCloudField(io(name), s);
                break;
            }
            case dem::fieldKind::idKind:
            {
                const dem::particleStore::idType* v =
                    static_cast<const dem::particleStore::idType*>(f->raw());
                labelList s(n);
                for (label i = 0; i < n; ++i)
                {
                    if (v[i] < 0 || v[i] > labelMax)
                    {
                        FatalErrorInFunction
                            << "particle " << name << ' ' << v[i]
                            << " does not fit a label: use 64-bit labels"
                            << exit(FatalError);
                    }
                    s[i] = label(v[i]);
                }
                writeCloudField(io(name), s);
                break;
            }
        }
    }

    List<scalar> speed(n);
    for (label i = 0; i < n; ++i) { speed[i] = mag(p.U()[i]); }
    writeCloudField(io("speed"), speed);

    writeCloudField(io("inMesh"), inMesh);

    return io("positions").path();
}


// ************************************************************************* //
