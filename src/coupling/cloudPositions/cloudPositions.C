#include "cloudPositions.H"
#include <cstring>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::cloudPositions::cloudClassName
(
    "Cloud<passiveParticle>"
);


// * * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * //

namespace
{
    //- Size of one binary entry: position and cell, as particle writes it
    constexpr std::size_t entrySize
    (
        sizeof(Foam::vector) + sizeof(Foam::label)
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cloudPositions::cloudPositions
(
    const IOobject& io,
    const vector* x,
    const label* cells,
    const label n
)
:
    regIOobject(io),
    xOut_(x),
    cellOut_(cells),
    nOut_(n)
{}


Foam::cloudPositions::cloudPositions(const IOobject& io)
:
    regIOobject(io),
    xOut_(nullptr),
    cellOut_(nullptr),
    nOut_(0)
{
    readData(readStream(word::null));
    close();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cloudPositions::readData(Istream& is)
{
    const label n = readLabel(is);
    x_.setSize(n);
    cells_.setSize(n);

    is.readBeginList(FUNCTION_NAME);

    if (is.format() == IOstream::ASCII)
    {
        for (label i = 0; i < n; ++i)
        {
            is >> x_[i] >> cells_[i];
        }
    }
    else
    {
        if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            FatalIOErrorInFunction(is)
                << "binary positions with a non-native label or scalar size"
                << exit(FatalIOError);
        }

        char buf[entrySize];
        for (label i = 0; i < n; ++i)
        {
            is.read(buf, entrySize);
            std::memcpy(&x_[i], buf, sizeof(vector));
            std::memcpy(&cells_[i], buf + sizeof(vector), sizeof(label));
        }
    }

    is.readEndList(FUNCTION_NAME);

    return is.good();
}


bool Foam::cloudPositions::writeData(Ostream& os) const
{
    os  << nOut_ << nl << token::BEGIN_LIST << nl;

    if (os.format() == IOstream::ASCII)
    {
        for (label i = 0; i < nOut_; ++i)
        {
            os  << xOut_[i] << token::SPACE << cellOut_[i] << nl;
        }
    }
    else
    {
        char buf[entrySize];
        for (label i = 0; i < nOut_; ++i)
        {
            std::memcpy(buf, &xOut_[i], sizeof(vector));
            std::memcpy(buf + sizeof(vector), &cellOut_[i], sizeof(label));
            os.write(buf, entrySize);
            os  << nl;
        }
    }

    os  << token::END_LIST << endl;

    return os.good();
}


// ************************************************************************* //
