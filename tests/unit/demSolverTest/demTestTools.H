// Shared helpers of the DEM engine tests
#ifndef demTestTools_H
#define demTestTools_H

#include "demCloud.H"
#include "IStringStream.H"
#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace demTest
{
using namespace Foam;

inline dictionary dictFrom(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

//- Two phases (light a, heavy b) and a wall material, one law
inline std::string materials
(
    const std::string& law,
    double e,
    double mu,
    const std::string& extra = ""
)
{
    const std::string common =
        " restitution " + std::to_string(e)
      + "; friction " + std::to_string(mu)
      + "; kn 1000; youngsModulus 5e7; poissonsRatio 0.3; ";
    return
        "contactModel " + law + ";"
        "phases { a { density 2500;" + common + "}"
        " b { density 7800;" + common + "} }"
        "wallMaterials { steel {" + common + "} }" + extra;
}

inline std::unique_ptr<dem::demCloud> makeCloud
(
    const std::string& s,
    const vector& g = Zero,
    const fileName& surfDir = fileName::null
)
{
    return std::unique_ptr<dem::demCloud>
    (
        new dem::demCloud(dictFrom(s), g, surfDir)
    );
}

//- Index of the particle with global id
inline label indexOf(const dem::particleStore& p, dem::particleStore::idType id)
{
    for (label i = 0; i < p.size(); ++i)
    {
        if (p.id()[i] == id) return i;
    }
    return -1;
}

} // End namespace demTest

#endif
