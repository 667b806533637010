#include "byteExchange.H"
#include "UIPstream.H"
#include "UOPstream.H"

std::vector<std::vector<char>> Foam::dem::byteExchange::exchange
(
    const std::vector<std::vector<char>>& out
)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    std::vector<std::vector<char>> in(nProcs);
    if (!Pstream::parRun())
    {
        if (!out.empty()) in[0] = out[0];
        return in;
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me || q >= label(out.size()) || out[q].empty()) continue;
        UOPstream os(q, buffers);
        os << label(out[q].size());
        os.write(out[q].data(), std::streamsize(out[q].size()));
    }
    labelList recvSizes;
    buffers.finishedSends(recvSizes);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me)
        {
            if (q < label(out.size())) in[q] = out[q];
            continue;
        }
        if (recvSizes[q] <= 0) continue;
        UIPstream is(q, buffers);
        label n = 0;
        is >> n;
        in[q].resize(n);
        if (n) is.read(in[q].data(), std::streamsize(n));
    }
    return in;
}


std::vector<std::vector<char>> Foam::dem::byteExchange::allGather
(
    const std::vector<char>& mine
)
{
    return exchange
    (
        std::vector<std::vector<char>>(Pstream::nProcs(), mine)
    );
}
