#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkFieldData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkIdTypeArray.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include "vtkCloudWriter.H"
#include "OSspecific.H"
#include "Pstream.H"
#include <fstream>
#include <sstream>
#include <iomanip>
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Value of attribute key="..." in an XML line; empty if absent
std::string attribute(const std::string& line, const std::string& key)
{
    const std::string tag(' ' + key + "=\"");
    const auto start = line.find(tag);
    if (start == std::string::npos)
    {
        return std::string();
    }
    const auto begin = start + tag.size();
    const auto end = line.find('"', begin);
    return line.substr(begin, end - begin);
}


//- Tolerance for comparing times
Foam::scalar timeTol(const Foam::scalar t)
{
    return 1e-10*Foam::max(Foam::scalar(1), Foam::mag(t));
}


//- A 3-component double array named name from n vectors
vtkSmartPointer<vtkDoubleArray> vectorArray
(
    const char* name,
    const Foam::vector* v,
    const Foam::label n
)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    double* data = a->GetPointer(0);
    for (Foam::label i = 0; i < n; ++i)
    {
        data[3*i] = v[i].x();
        data[3*i + 1] = v[i].y();
        data[3*i + 2] = v[i].z();
    }
    return a;
}


//- A scalar double array named name from f(i)
template<class Func>
vtkSmartPointer<vtkDoubleArray> scalarArray
(
    const char* name,
    const Foam::label n,
    Func f
)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfTuples(n);
    double* data = a->GetPointer(0);
    for (Foam::label i = 0; i < n; ++i)
    {
        data[i] = f(i);
    }
    return a;
}


//- The first n elements of a particle field as a VTK array of its name
vtkSmartPointer<vtkDataArray> fieldArray
(
    const Foam::dem::particleFieldBase& f,
    const Foam::label n
)
{
    using namespace Foam::dem;
    const char* name = f.name().c_str();
    switch (f.info().kind)
    {
        case fieldKind::vectorKind:
            return vectorArray(name, static_cast<const Foam::vector*>(f.raw()), n);
        case fieldKind::scalarKind:
            return scalarArray(name, n, [&](Foam::label i) { return f.component(i, 0); });
        case fieldKind::labelKind:
        {
            auto a = vtkSmartPointer<vtkIntArray>::New();
            a->SetName(name);
            a->SetNumberOfTuples(n);
            const Foam::label* v = static_cast<const Foam::label*>(f.raw());
            for (Foam::label i = 0; i < n; ++i) a->SetValue(i, v[i]);
            return a;
        }
        default:
        {
            auto a = vtkSmartPointer<vtkTypeInt64Array>::New();
            a->SetName(name);
            a->SetNumberOfTuples(n);
            const std::int64_t* v = static_cast<const std::int64_t*>(f.raw());
            for (Foam::label i = 0; i < n; ++i) a->SetValue(i, v[i]);
            return a;
        }
    }
}

//- The XML type name of a VTK array
const char* xmlType(vtkDataArray* a)
{
    switch (a->GetDataType())
    {
        case VTK_DOUBLE: return "Float64";
        case VTK_FLOAT: return "Float32";
        case VTK_INT: return "Int32";
        default: return "Int64";
    }
}


//- The .pvtp of a parallel write: the pieces of every processor, with the
//  arrays of poly (every piece has the same)
void writePvtp
(
    const Foam::fileName& file,
    const std::vector<std::string>& pieces,
    vtkPolyData* poly
)
{
    const Foam::fileName tmp(file + ".tmp");
    {
        std::ofstream os(tmp);
        os  << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"PPolyData\" version=\"1.0\""
            << " byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
            << "  <PPolyData GhostLevel=\"0\">\n"
            << "    <PPointData Scalars=\"d\" Vectors=\"U\">\n";
        vtkPointData* pd = poly->GetPointData();
        for (int k = 0; k < pd->GetNumberOfArrays(); ++k)
        {
            vtkDataArray* a = pd->GetArray(k);
            os  << "      <PDataArray type=\"" << xmlType(a) << "\" Name=\""
                << a->GetName() << "\" NumberOfComponents=\""
                << a->GetNumberOfComponents() << "\"/>\n";
        }
        os  << "    </PPointData>\n"
            << "    <PPoints>\n"
            << "      <PDataArray type=\"Float64\" Name=\"Points\""
            << " NumberOfComponents=\"3\"/>\n"
            << "    </PPoints>\n";
        for (const std::string& piece : pieces)
        {
            os  << "    <Piece Source=\"" << piece << "\"/>\n";
        }
        os  << "  </PPolyData>\n"
            << "</VTKFile>\n";
    }
    Foam::mv(tmp, file);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::vtkCloudWriter::readCollection()
{
    std::ifstream is(collectionFile());
    std::string line;
    const scalar t0 = time_.value();

    while (std::getline(is, line))
    {
        if (line.find("<DataSet") == std::string::npos)
        {
            continue;
        }
        const std::string t(attribute(line, "timestep"));
        const std::string part(attribute(line, "part"));
        const std::string file(attribute(line, "file"));
        if (t.empty() || file.empty())
        {
            continue;
        }
        const scalar time = std::stod(t);
        if (time <= t0 + timeTol(t0))
        {
            entries_.push_back
            (
                entry{time, label(part.empty() ? 0 : std::stol(part)), file}
            );
        }
    }
}


void Foam::vtkCloudWriter::purge()
{
    const label keep =
        time_.controlDict().getOrDefault<label>("purgeWrite", 0);
    if (keep <= 0) return;
    std::vector<scalar> times;
    for (const entry& e : entries_)
    {
        if (times.empty() || e.time != times.back()) times.push_back(e.time);
    }
    if (label(times.size()) <= keep) return;
    const scalar oldest = times[times.size() - keep];
    std::vector<entry> kept;
    for (const entry& e : entries_)
    {
        if (e.time < oldest)
        {
            if (Pstream::master())
            {
                const fileName f(vtkDir()/e.file);
                if (f.hasExt("pvtp"))
                {
                    // And its pieces: <stem>_<processor>.vtp
                    const std::string stem(f.lessExt().name() + '_');
                    for (const fileName& piece : readDir(f.path(), fileName::FILE))
                    {
                        if (piece.hasExt("vtp") && piece.find(stem) == 0)
                        {
                            Foam::rm(f.path()/piece);
                        }
                    }
                }
                Foam::rm(f);
            }
        }
        else
        {
            kept.push_back(e);
        }
    }
    entries_ = kept;
}


void Foam::vtkCloudWriter::writeCollection() const
{
    const fileName tmp(collectionFile() + ".tmp");
    {
        std::ofstream os(tmp);
        os  << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"0.1\""
            << " byte_order=\"LittleEndian\">\n"
            << "  <Collection>\n"
            << std::setprecision(16);
        for (const entry& e : entries_)
        {
            os  << "    <DataSet timestep=\"" << e.time << "\" group=\"\""
                << " part=\"" << e.part << "\" file=\"" << e.file
                << "\"/>\n";
        }
        os  << "  </Collection>\n"
            << "</VTKFile>\n";
    }
    Foam::mv(tmp, collectionFile());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vtkCloudWriter::vtkCloudWriter
(
    const Time& runTime,
    const word& cloudName,
    const wordList& phaseNames,
    const label compressionLevel
)
:
    time_(runTime),
    cloudName_(cloudName),
    phaseNames_(phaseNames),
    compressionLevel_(compressionLevel)
{
    if (compressionLevel_ < 1 || compressionLevel_ > 9)
    {
        FatalErrorInFunction
            << "compressionLevel " << compressionLevel_
            << " out of range 1 .. 9" << exit(FatalError);
    }
    readCollection();
}


Foam::vtkCloudWriter::vtkCloudWriter
(
    const Time& runTime,
    const dictionary& dict,
    const wordList& phaseNames
)
:
    time_(runTime),
    cloudName_(dict.lookupOrDefault<word>("cloudName", "demCloud")),
    phaseNames_(phaseNames),
    compressionLevel_(dict.lookupOrDefault<label>("compressionLevel", 1))
{
    if (cloudName_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "empty cloudName" << exit(FatalIOError);
    }
    if (compressionLevel_ < 1 || compressionLevel_ > 9)
    {
        FatalIOErrorInFunction(dict)
            << "compressionLevel " << compressionLevel_
            << " out of range 1 .. 9" << exit(FatalIOError);
    }
    readCollection();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::vtkCloudWriter::vtkDir() const
{
    return time_.globalPath()/"VTK";
}


Foam::fileName Foam::vtkCloudWriter::collectionFile() const
{
    return vtkDir()/(cloudName_ + ".pvd");
}


Foam::fileName Foam::vtkCloudWriter::write(const dem::particleStore& p)
{
    const label n = p.nOwned();
    const label nParts = Pstream::nProcs();

    auto relFile = [&](const label part)
    {
        std::string name(cloudName_ + '_' + std::to_string(time_.timeIndex()));
        if (Pstream::parRun())
        {
            name += '_' + std::to_string(part);
        }
        return fileName(cloudName_/(name + ".vtp"));
    };

    const fileName file(vtkDir()/relFile(Pstream::myProcNo()));
    mkDir(file.path());

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetData(vectorArray("Points", p.x(), n));

    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfTuples(n + 1);
    connectivity->SetNumberOfTuples(n);
    for (label i = 0; i < n; ++i)
    {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);

    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(verts);

    vtkPointData* pd = poly->GetPointData();
    // Every field declared for output, then the derived speed
    for (const dem::particleFieldBase* f : p.fields(dem::fieldFlag::output))
    {
        pd->AddArray(fieldArray(*f, n));
    }
    pd->AddArray
    (
        scalarArray("speed", n, [&](label i) { return mag(p.U()[i]); })
    );
    pd->SetActiveScalars("d");
    pd->SetActiveVectors("U");

    vtkNew<vtkDoubleArray> timeValue;
    timeValue->SetName("TimeValue");
    timeValue->InsertNextValue(time_.value());
    poly->GetFieldData()->AddArray(timeValue);
    vtkNew<vtkStringArray> names;
    names->SetName("phaseNames");
    for (const word& w : phaseNames_)
    {
        names->InsertNextValue(w.c_str());
    }
    poly->GetFieldData()->AddArray(names);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetHeaderTypeToUInt64();
    writer->SetCompressorTypeToZLib();
    writer->SetCompressionLevel(int(compressionLevel_));
    if (writer->Write() != 1)
    {
        FatalErrorInFunction
            << "vtkXMLPolyDataWriter failed to write " << file
            << exit(FatalError);
    }

    fileName listed(relFile(Pstream::myProcNo()));
    if (Pstream::parRun())
    {
        // One .pvtp per write, its pieces the processors' .vtp
        const word stem(cloudName_ + '_' + std::to_string(time_.timeIndex()));
        listed = cloudName_/(stem + ".pvtp");
        if (Pstream::master())
        {
            std::vector<std::string> pieces;
            for (label part = 0; part < nParts; ++part)
            {
                pieces.push_back(relFile(part).name());
            }
            writePvtp(vtkDir()/listed, pieces, poly);
        }
    }

    const scalar t = time_.value();
    entries_.erase
    (
        std::remove_if
        (
            entries_.begin(), entries_.end(),
            [&](const entry& e) { return e.time >= t - timeTol(t); }
        ),
        entries_.end()
    );
    entries_.push_back(entry{t, 0, listed});
    purge();

    if (Pstream::master())
    {
        writeCollection();
    }

    return file;
}


// ************************************************************************* //
