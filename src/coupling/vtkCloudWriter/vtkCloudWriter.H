/*---------------------------------------------------------------------------*\
Class
    Foam::vtkCloudWriter

Description
    Writes the owned DEM particles as VTK XML PolyData with the VTK library
    (vtkXMLPolyDataWriter, appended raw binary, zlib compressed), one file
    per write time
    \verbatim
        <case>/VTK/<cloudName>/<cloudName>_<timeIndex>.vtp
    \endverbatim
    (<cloudName>_<timeIndex>_<proc>.vtp in parallel) and the ParaView
    collection <case>/VTK/<cloudName>.pvd listing every written time.
    With controlDict's purgeWrite N > 0 only the N latest times are kept
    (older .vtp files are deleted), like OpenFOAM's time directories.

    Points are the particle centres (double) with one vertex cell each;
    point data: d, mass, speed (scalars), U, omega (vectors), phase
    (int32), id (int64); field data: TimeValue and phaseNames.

    The collection is rewritten at every write (master only). Existing
    entries are read at construction; entries later than the start time
    and entries at or after the time being written are dropped, so that a
    restart (startFrom latestTime) keeps the history before it.

Usage
    \table
        Property         | Description                 | Required | Default
        cloudName        | name of files and folder     | no       | demCloud
        compressionLevel | zlib level 1 (fast) .. 9     | no       | 1
    \endtable

    Example:
    \verbatim
        vtkCloudWriter vtkWriter(runTime, dict, cloud.materials().names());
        if (runTime.writeTime()) vtkWriter.write(cloud.particles());
    \endverbatim

SourceFiles
    vtkCloudWriter.C
\*---------------------------------------------------------------------------*/
#ifndef vtkCloudWriter_H
#define vtkCloudWriter_H

#include "particleStore.H"
#include "Time.H"
#include "wordList.H"
#include <vector>

namespace Foam
{

class vtkCloudWriter
{
public:

    //- One entry of the collection
    struct entry
    {
        scalar time;
        label part;
        fileName file;
    };

private:

    // Private Data

        //- Time (path, value, index)
        const Time& time_;

        //- Name of the cloud
        word cloudName_;

        //- Names of the phases (field data)
        wordList phaseNames_;

        //- zlib compression level
        label compressionLevel_;

        //- Collection entries, in time order
        std::vector<entry> entries_;


    // Private Member Functions

        //- Read an existing collection, keep entries up to the start time
        void readCollection();

        //- Write the collection (master)
        void writeCollection() const;

        //- Keep the purgeWrite (controlDict, > 0) latest times: delete the
        //- older .vtp files and their collection entries
        void purge();

public:

    // Constructors

        //- Construct from components
        vtkCloudWriter
        (
            const Time& runTime,
            const word& cloudName = "demCloud",
            const wordList& phaseNames = wordList(),
            const label compressionLevel = 1
        );

        //- Construct from a dictionary (see Usage)
        vtkCloudWriter
        (
            const Time& runTime,
            const dictionary& dict,
            const wordList& phaseNames = wordList()
        );


    // Member Functions

        const word& cloudName() const { return cloudName_; }

        //- The VTK folder: <case>/VTK
        fileName vtkDir() const;

        //- The collection file: <case>/VTK/<cloudName>.pvd
        fileName collectionFile() const;

        //- Entries of the collection
        const std::vector<entry>& entries() const { return entries_; }

        //- Write the owned particles at the current time; returns the file
        fileName write(const dem::particleStore& p);
};

} // End namespace Foam

#endif
