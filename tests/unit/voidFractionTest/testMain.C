// GoogleTest main for the void-fraction and interpolation tests: OpenFOAM errors become
// exceptions so that bad-input tests can catch them.
#include "error.H"
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    return RUN_ALL_TESTS();
}
