#include "cloudReader.H"
#include "cloudPositions.H"
#include "IOField.H"
#include "cloud.H"
#include "Time.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::IOobject cloudIO
(
    const Foam::polyMesh& mesh,
    const Foam::word& cloudName,
    const Foam::word& timeName,
    const Foam::word& name
)
{
    return Foam::IOobject
    (
        name,
        timeName.empty() ? mesh.time().timeName() : timeName,
        Foam::cloud::prefix/cloudName,
        mesh,
        Foam::IOobject::MUST_READ,
        Foam::IOobject::NO_WRITE,
        false
    );
}


template<class Type>
void readField
(
    const Foam::IOobject& io,
    const Foam::label n,
    Foam::List<Type>& values
)
{
    Foam::IOField<Type> f(io);
    if (f.size() != n)
    {
        FatalErrorInFunction
            << f.objectPath() << " has " << f.size() << " values, positions "
            << n << Foam::exit(Foam::FatalError);
    }
    values.transfer(f);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

bool Foam::cloudReader::found
(
    const polyMesh& mesh,
    const word& cloudName,
    const word& timeName
)
{
    return isFile(cloudIO(mesh, cloudName, timeName, "positions").objectPath())
        || isFile
           (
               cloudIO(mesh, cloudName, timeName, "positions").objectPath()
             + ".gz"
           );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudReader::cloudReader
(
    const polyMesh& mesh,
    const word& cloudName,
    const word& timeName
)
{
    auto io = [&](const word& name)
    {
        return cloudIO(mesh, cloudName, timeName, name);
    };

    List<vector> x;
    {
        cloudPositions pos(io("positions"));
        x = pos.positions();
        cells_ = pos.cells();
    }
    const label n = x.size();
    particles_.resizeOwned(n);
    std::copy(x.begin(), x.end(), particles_.x());
    const unsigned flags = dem::fieldFlag::output | dem::fieldFlag::restart;
    for (const dem::particleFieldBase* cf : particles_.fields(flags))
    {
        dem::particleFieldBase& f = *particles_.findField(cf->name());
        const word name(f.name());
        switch (f.info().kind)
        {
            case dem::fieldKind::scalarKind:
            {
                List<scalar> v;
                readField(io(name), n, v);
                std::copy(v.begin(), v.end(), static_cast<scalar*>(f.raw()));
                break;
            }
            case dem::fieldKind::vectorKind:
            {
                List<vector> v;
                readField(io(name), n, v);
                std::copy(v.begin(), v.end(), static_cast<vector*>(f.raw()));
                break;
            }
            default:
            {
                labelList v;
                readField(io(name), n, v);
                for (label i = 0; i < n; ++i) f.setComponent(i, 0, v[i]);
                break;
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::dem::particleStore::idType Foam::cloudReader::maxId() const
{
    dem::particleStore::idType m = -1;
    for (label i = 0; i < size(); ++i)
    {
        m = std::max(m, particles_.id()[i]);
    }
    return m;
}


void Foam::cloudReader::addTo
(
    dem::particleStore& p,
    const dem::materialTable& materials
) const
{
    const label* phase = particles_.phase();
    for (label i = 0; i < size(); ++i)
    {
        if (phase[i] < 0 || phase[i] >= materials.nPhases())
        {
            FatalErrorInFunction
                << "particle " << particles_.id()[i] << " has phase "
                << phase[i] << ", there are " << materials.nPhases()
                << " phases" << exit(FatalError);
        }
    }
    for (label i = 0; i < size(); ++i)
    {
        p.addFrom(particles_, i);
    }
    p.setMassAndInertia(materials.densities());
}
