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

    {
        cloudPositions pos(io("positions"));
        x_ = pos.positions();
        cells_ = pos.cells();
    }
    const label n = x_.size();

    readField(io("U"), n, U_);
    readField(io("omega"), n, omega_);
    readField(io("d"), n, d_);
    readField(io("phase"), n, phase_);

    labelList id;
    readField(io("id"), n, id);
    id_.setSize(n);
    forAll(id, i)
    {
        id_[i] = id[i];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::dem::particleStore::idType Foam::cloudReader::maxId() const
{
    dem::particleStore::idType m = -1;
    for (const auto i : id_)
    {
        m = std::max(m, i);
    }
    return m;
}


void Foam::cloudReader::addTo
(
    dem::particleStore& p,
    const dem::materialTable& materials
) const
{
    forAll(x_, i)
    {
        if (phase_[i] < 0 || phase_[i] >= materials.nPhases())
        {
            FatalErrorInFunction
                << "particle " << id_[i] << " has phase " << phase_[i]
                << ", there are " << materials.nPhases() << " phases"
                << exit(FatalError);
        }
        p.addWithId
        (
            x_[i], U_[i], omega_[i], d_[i], phase_[i],
            materials.density(phase_[i]), id_[i]
        );
    }
}


// ************************************************************************* //
