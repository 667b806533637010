#include "kernelVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(kernelVoidFraction, 0);
    addToRunTimeSelectionTable(voidFractionModel, kernelVoidFraction, dictionary);
}


Foam::kernelVoidFraction::kernelVoidFraction
(
    const dictionary& dict,
    const fvMesh& mesh,
    const particleLocator& locator
)
:
    voidFractionModel(mesh, locator),
    bandwidth_(dict.getOrDefault<scalar>("bandwidth", 1)),
    bandwidthLength_(dict.getOrDefault<scalar>("bandwidthLength", 0)),
    cutoff_(dict.getOrDefault<scalar>("cutoff", 3)),
    stamp_(),
    current_(0)
{
    for (const word& key : dict.toc())
    {
        if
        (
            key != "type" && key != "bandwidth" && key != "bandwidthLength"
         && key != "cutoff"
        )
        {
            FatalIOErrorInFunction(dict)
                << "voidFraction kernel: unknown entry " << key
                << " (valid: bandwidth, bandwidthLength, cutoff)"
                << exit(FatalIOError);
        }
    }
    if (dict.found("bandwidth") && dict.found("bandwidthLength"))
    {
        FatalIOErrorInFunction(dict)
            << "voidFraction kernel: give bandwidth (in particle diameters)"
               " or bandwidthLength (in metres), not both"
            << exit(FatalIOError);
    }
    if (dict.found("bandwidthLength"))
    {
        const scalar maxLength = mesh.bounds().mag();
        if (!(bandwidthLength_ > 0 && bandwidthLength_ <= maxLength))
        {
            FatalIOErrorInFunction(dict)
                << "voidFraction kernel: bandwidthLength " << bandwidthLength_
                << " m outside (0, " << maxLength
                << "] (the mesh's bounding-box diagonal)"
                << exit(FatalIOError);
        }
        bandwidth_ = 0;
    }
    else if (!(bandwidth_ > 0 && bandwidth_ <= 10))
    {
        FatalIOErrorInFunction(dict)
            << "voidFraction kernel: bandwidth " << bandwidth_
            << " (particle diameters) outside (0, 10]"
            << exit(FatalIOError);
    }
    if (!(cutoff_ >= 1 && cutoff_ <= 5))
    {
        FatalIOErrorInFunction(dict)
            << "voidFraction kernel: cutoff " << cutoff_
            << " (in units of the bandwidth) outside [1, 5]"
            << exit(FatalIOError);
    }
}


void Foam::kernelVoidFraction::beginWeights()
{
    if (stamp_.size() != mesh_.nCells() || current_ > labelMax - 2)
    {
        stamp_.setSize(mesh_.nCells());
        stamp_ = -1;
        current_ = 0;
    }
}


void Foam::kernelVoidFraction::addParticle
(
    const point& x,
    const scalar d,
    const label celli
)
{
    const scalar s = sigma(d);
    const scalar rc2 = sqr(cutoff_*s);
    const scalar c = -0.5/sqr(s);
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();
    const labelListList& cellCells = mesh_.cellCells();

    const label start = cells_.size();
    ++current_;
    queue_.clear();
    queue_.append(celli);
    stamp_[celli] = current_;
    for (label q = 0; q < queue_.size(); ++q)
    {
        const label k = queue_[q];
        append(k, magSqr(C[k] - x));
        for (const label nbr : cellCells[k])
        {
            if (stamp_[nbr] != current_)
            {
                stamp_[nbr] = current_;
                if (magSqr(C[nbr] - x) <= rc2)
                {
                    queue_.append(nbr);
                }
            }
        }
    }

    // r^2 -> V exp(-(r^2 - r2min)/(2 sigma^2)): the common factor
    // exp(-r2min/(2 sigma^2)) cancels in the normalisation and keeps the
    // nearest cell's weight V (no underflow for narrow kernels)
    scalar r2min = GREAT;
    for (label e = start; e < cells_.size(); ++e)
    {
        r2min = min(r2min, weights_[e]);
    }
    for (label e = start; e < cells_.size(); ++e)
    {
        weights_[e] = V[cells_[e]]*exp(c*(weights_[e] - r2min));
    }
}
