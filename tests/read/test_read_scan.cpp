// Scans in: every format reads the same values at the same world points, DICOM and the shared
// NIfTI land where their headers say (checked by code independent of the reader), and broken
// input fails with one line, a documented exit code and no output.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vdbmesh::test {
namespace {

namespace fs = std::filesystem;

DenseImage
formatPhantom()
{
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {20, 18, 16};
    p.spacing = {{0.75, 0.5, 1.25}};  // exact in float32 headers (NIfTI)
    p.radius = 5.0;
    p.origin = {{-10.5, 20.25, -800.0}};
    p.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
    return makePhantom(p);
}

TEST(ScanInput, EveryFormatReadsTheSameValuesAtTheSameWorldPoints)
{
    TempDir dir;
    const DenseImage truth = formatPhantom();
    for (const char* ext : {".nii", ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd", ".vdb"}) {
        // Not phantom.nii.gz beside phantom.nii: that pair is refused (ITK would read the .nii).
        const std::string path = dir.file(
            std::string(std::strcmp(ext, ".nii.gz") == 0 ? "phantom-gz" : "phantom") + ext);
        if (isVdbPath(path)) {
            writeVdb(path, denseToScan(truth));
        } else {
            writeImage(path, truth);
        }
        const Scan scan = readScan(path, {});
        ASSERT_EQ(scan.indexBox, openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(19, 17, 15)))
            << ext;
        auto acc = scan.grid->getConstAccessor();
        for (int k = 0; k < 16; ++k)
            for (int j = 0; j < 18; ++j)
                for (int i = 0; i < 20; ++i) {
                    ASSERT_EQ(
                        acc.getValue(openvdb::Coord(i, j, k)), truth.values[truth.index(i, j, k)])
                        << ext;
                }
        for (auto c : {std::array<double, 3>{0, 0, 0}, {19, 17, 15}, {3.5, 2.25, 7}}) {
            const auto a = scan.geometry.indexToWorld(c[0], c[1], c[2]);
            const auto b = truth.geometry.indexToWorld(c[0], c[1], c[2]);
            for (int x = 0; x < 3; ++x) EXPECT_NEAR(a[x], b[x], 1e-9) << ext;
        }
    }
}

TEST(ScanInput, IntegerVoxelTypesAreRead)
{
    TempDir dir;
    using ShortImage = itk::Image<short, 3>;
    auto image = ShortImage::New();
    ShortImage::SizeType size;
    size[0] = 6, size[1] = 5, size[2] = 4;
    image->SetRegions(size);
    image->Allocate();
    short v = -1024;
    for (itk::ImageRegionIterator<ShortImage> it(image, image->GetLargestPossibleRegion());
         !it.IsAtEnd(); ++it)
        it.Set(v += 7);
    auto writer = itk::ImageFileWriter<ShortImage>::New();
    writer->SetFileName(dir.file("int16.nii.gz"));
    writer->SetInput(image);
    writer->Update();
    const DenseImage read = readImage(dir.file("int16.nii.gz"));
    ASSERT_EQ(read.voxelCount(), 120u);
    EXPECT_EQ(read.values.front(), -1017.0f);
    EXPECT_EQ(read.values.back(), float(-1024 + 7 * 120));
}

// ---- geometry against headers read by independent code --------------------------------------

struct Box
{
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    void add(const std::array<double, 3>& p)
    {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    }
};

Box
meshBox(const std::string& inp)
{
    Box b;
    for (const auto& n : readInp(inp).mesh.nodes) b.add(n);
    return b;
}

void
expectBoxesWithin(const Box& mesh, const Box& voxels, const std::array<double, 3>& tolerance,
    const std::string& what)
{
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(mesh.lo[a], voxels.lo[a], tolerance[a]) << what << " axis " << a;
        EXPECT_NEAR(mesh.hi[a], voxels.hi[a], tolerance[a]) << what << " axis " << a;
    }
}

std::vector<double>
numbers(const std::string& s)
{
    std::vector<double> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, '\\')) out.push_back(std::stod(item));
    return out;
}

TEST(ScanInput, DicomSeriesLandsWhereItsHeadersSay)
{
    VDBMESH_REQUIRE_SHARED(dicom, "totalseg-ct-dicom/dicom");
    TempDir dir;
    const auto info = runCommand(cliPath() + " info '" + dicom + "'", dir.path().string());
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("20 slices of 512 x 512"), std::string::npos) << info.out;
    const double iso = 400;
    const auto run =
        runCommand(cliPath() + " mesh '" + dicom + "' --iso 400 --min-volume 0 -o m.inp -q",
            dir.path().string());
    ASSERT_EQ(run.exitCode, 0) << run.err;

    // Independent: physical points from ImagePositionPatient, ImageOrientationPatient and
    // PixelSpacing of every slice; voxel values through GDCM's decoder, in HU.
    Box voxels;
    std::array<double, 3> spacing{};
    for (const auto& e : fs::directory_iterator(dicom)) {
        auto io = itk::GDCMImageIO::New();
        using Slice = itk::Image<float, 2>;
        auto reader = itk::ImageFileReader<Slice>::New();
        reader->SetImageIO(io);
        reader->SetFileName(e.path().string());
        reader->Update();
        std::string ipp, iop, ps;
        ASSERT_TRUE(io->GetValueFromTag("0020|0032", ipp) &&
            io->GetValueFromTag("0020|0037", iop) && io->GetValueFromTag("0028|0030", ps));
        const auto p = numbers(ipp), o = numbers(iop), s = numbers(ps);
        spacing = {s[1], s[0], 2.0};
        const Slice* img = reader->GetOutput();
        const auto size = img->GetLargestPossibleRegion().GetSize();
        const float* v = img->GetBufferPointer();
        for (std::size_t r = 0; r < size[1]; ++r) {
            for (std::size_t c = 0; c < size[0]; ++c) {
                if (v[r * size[0] + c] < iso) continue;
                // DICOM: column index steps along the row direction by the column spacing.
                voxels.add({p[0] + c * s[1] * o[0] + r * s[0] * o[3],
                    p[1] + c * s[1] * o[1] + r * s[0] * o[4],
                    p[2] + c * s[1] * o[2] + r * s[0] * o[5]});
            }
        }
    }
    expectBoxesWithin(meshBox(dir.file("m.inp")), voxels, spacing, "DICOM");
}

// Reads a .nii.gz with zlib: header fields, the sform, and int16 voxels.
struct RawNifti
{
    int dims[3];
    float srow[3][4];
    std::vector<std::int16_t> voxels;
};

RawNifti
readNiftiInt16(const std::string& path)
{
    gzFile f = gzopen(path.c_str(), "rb");
    std::vector<char> header(352);
    gzread(f, header.data(), 352);
    RawNifti n;
    std::int16_t dim[8], datatype;
    float voxOffset;
    std::memcpy(dim, header.data() + 40, 16);
    std::memcpy(&datatype, header.data() + 70, 2);
    std::memcpy(&voxOffset, header.data() + 108, 4);
    std::memcpy(n.srow, header.data() + 280, 48);
    EXPECT_EQ(datatype, 4) << "expected int16";
    for (int a = 0; a < 3; ++a) n.dims[a] = dim[a + 1];
    gzseek(f, long(voxOffset), SEEK_SET);
    n.voxels.resize(std::size_t(n.dims[0]) * n.dims[1] * n.dims[2]);
    gzread(f, n.voxels.data(), unsigned(n.voxels.size() * 2));
    gzclose(f);
    return n;
}

TEST(ScanInput, PermutedNiftiLandsWhereItsAffineSays)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    TempDir dir;
    const auto info = runCommand(cliPath() + " info '" + ct + "'", dir.path().string());
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("P-I-R"), std::string::npos) << info.out;
    ASSERT_EQ(runCommand(cliPath() + " mesh '" + ct + "' --iso 250 --min-volume 0 -o lps.inp -q",
                  dir.path().string())
                  .exitCode,
        0);
    ASSERT_EQ(
        runCommand(cliPath() + " mesh '" + ct + "' --iso 250 --min-volume 0 --ras -o ras.inp -q",
            dir.path().string())
            .exitCode,
        0);

    const RawNifti n = readNiftiInt16(ct);
    Box ras, lps;
    for (int k = 0; k < n.dims[2]; ++k)
        for (int j = 0; j < n.dims[1]; ++j)
            for (int i = 0; i < n.dims[0]; ++i) {
                if (n.voxels[std::size_t(i) +
                        std::size_t(n.dims[0]) * (j + std::size_t(n.dims[1]) * k)] < 250)
                    continue;
                std::array<double, 3> p;
                for (int r = 0; r < 3; ++r)
                    p[r] = n.srow[r][0] * i + n.srow[r][1] * j + n.srow[r][2] * k + n.srow[r][3];
                ras.add(p);
                lps.add({-p[0], -p[1], p[2]});  // NIfTI's world is RAS; ITK's is LPS
            }
    expectBoxesWithin(meshBox(dir.file("lps.inp")), lps, {1.5, 1.5, 1.5}, "LPS");
    expectBoxesWithin(meshBox(dir.file("ras.inp")), ras, {1.5, 1.5, 1.5}, "RAS");
}

// A NIfTI whose sform ITK 5.2 refuses (nifti_sform.h says why): written by nibabel, meshed,
// and every node checked against nibabel's own affine of the voxels >= iso.
nlohmann::json
nibabel(const TempDir& dir, const std::string& arguments)
{
    const auto r = runCommand(
        "/usr/bin/python3 " VDBMESH_SOURCE_DIR "/tests/support/nibabel_nifti.py " + arguments,
        dir.path().string());
    if (r.exitCode != 0) throw std::runtime_error("nibabel_nifti.py failed: " + r.err);
    return r.out.empty() ? nlohmann::json() : nlohmann::json::parse(r.out);
}

TEST(ScanInput, SformItkRefusesLandsWhereNibabelPutsIt)
{
    if (runCommand("/usr/bin/python3 -c 'import nibabel, meshio'", ".").exitCode != 0)
        GTEST_SKIP() << "nibabel or meshio is not installed (scripts/setup.sh installs both)";
    TempDir dir;
    nibabel(dir, "write verse.nii 0");
    nibabel(dir, "write sheared.nii 0.01");
    const auto info = runCommand(cliPath() + " info verse.nii", dir.path().string());
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("orientation from the sform (sform_code 2; ITK 5.2 refuses it)"),
        std::string::npos)
        << info.out;
    EXPECT_NE(info.out.find("P-I-R"), std::string::npos) << info.out;
    // Streamed (the default for a NIfTI) and read whole: the same file, nodes where nibabel
    // puts the voxels (iso 200 between 0 and 400 puts every edge point at a midpoint).
    for (const std::string streaming : {"", " --no-streaming"}) {
        const auto run = runCommand(cliPath() + " mesh verse.nii --iso 200 --relax 0 -q -o verse" +
                (streaming.empty() ? "" : "_whole") + ".vtu" + streaming,
            dir.path().string());
        ASSERT_EQ(run.exitCode, 0) << run.err;
    }
    EXPECT_EQ(readBytes(dir.file("verse.vtu")), readBytes(dir.file("verse_whole.vtu")));
    const auto check = nibabel(dir, "check verse.nii verse.vtu 200");
    EXPECT_GT(check["inside_voxels"].get<int>(), 1000);
    EXPECT_LE(check["farthest_node"].get<double>(), 0.5 + 1e-4) << check.dump();
    EXPECT_EQ(check["inside_voxels_without_node"].get<int>(), 0) << check.dump();
    // The check can fail: against the sheared affine (a 0.25 voxel shift across the scan)
    // the same mesh is off by more than its tolerance.
    EXPECT_GT(nibabel(dir, "check sheared.nii verse.vtu 200")["farthest_node"].get<double>(), 0.6);
    // The same header sheared by 1e-2 is refused, with the deviation, and leaves no file.
    const auto sheared =
        runCommand(cliPath() + " mesh sheared.nii --iso 200 -o sheared.vtu", dir.path().string());
    EXPECT_EQ(sheared.exitCode, 3);
    EXPECT_NE(sheared.err.find("sheared.nii: the sform's axes are not orthonormal (largest "
                               "|R^T R - I| is 0.0099"),
        std::string::npos)
        << sheared.err;
    EXPECT_FALSE(fs::exists(dir.file("sheared.vtu")));
}

// An NRRD header VTK and teem read but ITK 5.2 refuses ("Error interpreting nrrd spacing
// (nrrdSpacingStatusScalarWithSpace)"): `spacings` beside `space`, its data in 93 numbered
// slice files. Read by vdbmesh, it meshes to the same elements and nodes as the same voxels
// in a standard NRRD that ITK reads.
TEST(ScanInput, NrrdThatVtkReadsIsRead)
{
    TempDir dir;
    PhantomParams p;
    p.shape = PhantomShape::SPHERE;
    p.dims = {20, 18, 93};
    p.spacing = {{0.75, 0.5, 0.25}};
    p.radius = 5.0;
    p.origin = {{-10.5, 20.25, -800.0}};
    const DenseImage image = makePhantom(p);
    writeImage(dir.file("standard.nrrd"), image);
    std::ofstream(dir.file("quarter.nhdr"))
        << "NRRD0004\n# as VTK's sample data writes it\ntype: float\ndimension: 3\n"
           "space: 3D-left-handed\nsizes: 20 18 93\nspacings: 0.75 0.5 0.25\n"
           "space origin: (-10.5,20.25,-800)\nendian: little\nencoding: raw\n"
           "data file: quarter.%d 1 93 1\n";
    const std::size_t slice = 20 * 18;
    for (int z = 0; z < 93; ++z) {
        std::ofstream(dir.file("quarter." + std::to_string(z + 1)), std::ios::binary)
            .write(reinterpret_cast<const char*>(image.values.data() + slice * std::size_t(z)),
                std::streamsize(slice * sizeof(float)));
    }
    const auto info = runCommand(cliPath() + " info quarter.nhdr", dir.path().string());
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("NRRD `spacings` with `space: 3D-left-handed`"), std::string::npos)
        << info.out;
    EXPECT_NE(info.out.find("spacing     0.75 x 0.5 x 0.25 mm"), std::string::npos) << info.out;
    for (const std::string name : {"quarter.nhdr", "standard.nrrd"}) {
        const auto run = runCommand(
            cliPath() + " mesh " + name + " --iso 0.5 -q -o " + name + ".inp", dir.path().string());
        ASSERT_EQ(run.exitCode, 0) << name << ": " << run.err;
    }
    auto body = [&](const std::string& file) {
        const std::string bytes = readBytes(dir.file(file));
        return bytes.substr(bytes.find("*NODE"));
    };
    EXPECT_GT(body("quarter.nhdr.inp").size(), 10000u);
    EXPECT_EQ(body("quarter.nhdr.inp"), body("standard.nrrd.inp"));
    EXPECT_NE(readBytes(dir.file("quarter.nhdr.inp")).find("NRRD `spacings`"), std::string::npos);
}

// ---- broken input --------------------------------------------------------------------------

std::size_t
visibleFiles(const TempDir& dir, const std::string& keep)
{
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        const std::string name = e.path().filename().string();
        if (!isCommandCapture(name) && name.rfind(keep, 0) != 0) ++n;
    }
    return n;
}

void
patchFile(const std::string& path, std::size_t offset, const void* bytes, std::size_t n)
{
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(offset));
    f.write(static_cast<const char*>(bytes), std::streamsize(n));
}

// A DICOM file rewritten with native (uncompressed) pixel data, its header kept, as ITK's
// DICOM examples decompress.
void
decompressDicom(const std::string& in, const std::string& out)
{
    using Slice = itk::Image<std::int16_t, 2>;
    auto io = itk::GDCMImageIO::New();
    auto reader = itk::ImageFileReader<Slice>::New();
    reader->SetImageIO(io);
    reader->SetFileName(in);
    reader->Update();
    io->SetUseCompression(false);
    io->KeepOriginalUIDOn();
    // The shared sample is anonymised to an empty SOP Class UID, which GDCM will not write.
    itk::EncapsulateMetaData<std::string>(
        io->GetMetaDataDictionary(), "0008|0016", "1.2.840.10008.5.1.4.1.1.2");
    auto writer = itk::ImageFileWriter<Slice>::New();
    writer->UseInputMetaDataDictionaryOff();
    writer->SetImageIO(io);
    writer->SetInput(reader->GetOutput());
    writer->SetFileName(out);
    writer->Update();
}

struct BrokenCase
{
    std::string name;  // input file or directory, made inside "in_" names
    std::string args;  // extra arguments
    int exitCode;
    std::string message;  // a phrase the error must contain
};

TEST(ScanInput, BrokenInputFailsClearlyWithBoundedMemory)
{
    TempDir dir;
    DenseImage good = formatPhantom();
    writeImage(dir.file("in_good.nii"), good);
    const auto size = fs::file_size(dir.file("in_good.nii"));
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_truncated.nii"));
    fs::resize_file(dir.file("in_truncated.nii"), size / 2);
    // NIfTI-1 header: dim[1..3] at byte 42, pixdim[1] at byte 80.
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_huge.nii"));
    const std::int16_t huge[3] = {32000, 32000, 32000};
    patchFile(dir.file("in_huge.nii"), 42, huge, sizeof huge);
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_zero_spacing.nii"));
    const float zero = 0.0f, nan = std::nanf("");
    patchFile(dir.file("in_zero_spacing.nii"), 80, &zero, 4);
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_nan_spacing.nii"));
    patchFile(dir.file("in_nan_spacing.nii"), 80, &nan, 4);
    // vox_offset (byte 108) far beyond any file: once allocated as a skip buffer (fuzz finding).
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_far_offset.nii"));
    const float farOffset = 1e30f;
    patchFile(dir.file("in_far_offset.nii"), 108, &farOffset, 4);
    // And -6.5e37: its conversion to an integer offset was undefined (fuzz finding, UBSan).
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_negative_offset.nii"));
    const float negativeOffset = -6.5e37f;
    patchFile(dir.file("in_negative_offset.nii"), 108, &negativeOffset, 4);
    // Float data (datatype 16) with bitpix (byte 72) 1 and dims that fit in memory but not in
    // the file: sized by bitpix (0 bytes a voxel) the data looked present, and ITK allocated by
    // the datatype before finding it short (fuzz finding).
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_bitpix_lies.nii"));
    const std::int16_t big[3] = {1000, 1000, 100}, bitpix1 = 1;
    patchFile(dir.file("in_bitpix_lies.nii"), 42, big, sizeof big);
    patchFile(dir.file("in_bitpix_lies.nii"), 72, &bitpix1, 2);
    // A negative dimension, which niftilib reads as 1, beside two large ones (fuzz finding).
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_negative_dim.nii"));
    const std::int16_t negativeDim[3] = {20483, -1, 11375};
    patchFile(dir.file("in_negative_dim.nii"), 42, negativeDim, sizeof negativeDim);
    // No NIfTI-1 magic (byte 344): niftilib reads ANALYZE 7.5 from offset 0, unscaled, and
    // vdbmesh's reader read NIfTI-1 (fuzz finding: the two reads differed). And a NIfTI-2
    // header size, which ITK 5.2 cannot read.
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_no_magic.nii"));
    patchFile(dir.file("in_no_magic.nii"), 344, "n+0", 4);
    fs::copy_file(dir.file("in_no_magic.nii"), dir.file("in_nifti2.nii"));
    const std::int32_t nifti2Size = 540;
    patchFile(dir.file("in_nifti2.nii"), 0, &nifti2Size, 4);
    // A NaN in the sform (srow_x[0], byte 280): ITK's reader aborted the process (fuzz finding).
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_nan_sform.nii"));
    patchFile(dir.file("in_nan_sform.nii"), 280, &nan, 4);
    // The same with a wrong sizeof_hdr, which niftilib accepts: the checks must still run.
    fs::copy_file(dir.file("in_nan_sform.nii"), dir.file("in_nan_sform_bad_size.nii"));
    const std::int32_t badSize = 0x0300015c;
    patchFile(dir.file("in_nan_sform_bad_size.nii"), 0, &badSize, 4);
    {
        std::ofstream(dir.file("in_negative_spacing.mha"))
            << "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = -1 1 1\n"
               "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n"
            << std::string(32, '\0');
        std::ofstream(dir.file("in_unknown.xyz")) << "not an image";
        // What MetaIO refuses, and leaks on (fuzz findings): a key twice, an unknown type.
        std::ofstream(dir.file("in_key_twice.mha"))
            << "ObjectType = Image\nNDims = 3\nDimSize = 1 1 6\nDimSize = 2 2 2\n"
               "ElementType = MET_SHORT\nElementDataFile = LOCAL\n"
            << std::string(16, '\0');
        // A key of 300 characters: MetaIO's strcpy into its field buffer aborted the process
        // ("buffer overflow detected", exit 134; fuzz finding).
        std::ofstream(dir.file("in_long_key.mha"))
            << std::string(300, 'K')
            << " = Image\nNDims = 3\nDimSize = 2 2 2\n"
               "ElementType = MET_SHORT\nElementDataFile = LOCAL\n"
            << std::string(16, '\0');
        // A line that starts with a NUL: read as blank here and otherwise by MetaIO, which took
        // the data from another offset (fuzz finding: streamed and whole reads differed).
        std::ofstream(dir.file("in_nul_line.mha"), std::ios::binary)
            << "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_SHORT\n"
            << std::string(1, '\0') << "MET_SHORT\nElementDataFile = LOCAL\n"
            << std::string(16, '\0');
        // Text voxels (BinaryData not true): MetaIO stops at a word it cannot read and leaves
        // the rest undefined, without an error (fuzz finding: `BinaryData = age` meshed zeros).
        std::ofstream(dir.file("in_text_voxels.mha"))
            << "ObjectType = Image\nNDims = 3\nBinaryData = False\nDimSize = 2 2 2\n"
               "ElementType = MET_SHORT\nElementDataFile = LOCAL\n1 2 3 4 5 6 7 x\n";
        // Carriage returns inside a line: LOCAL here, a file name to MetaIO (which leaked).
        std::ofstream(dir.file("in_cr_in_line.mha"), std::ios::binary)
            << "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_SHORT\n"
               "ElementDataFile =\r\r LOCAL\n"
            << std::string(16, '\0');
        std::ofstream(dir.file("in_unknown_type.mha"))
            << "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_FOO\n"
               "ElementDataFile = LOCAL\n"
            << std::string(16, '\0');
        // 3000 of the 16000 bytes the header promises: ITK read it, said "data not read
        // completely" on stderr and meshed what was there.
        std::ofstream(dir.file("in_short.mhd"))
            << "ObjectType = Image\nNDims = 3\nDimSize = 20 20 20\nElementType = MET_SHORT\n"
               "ElementDataFile = in_short.raw\n";
        std::ofstream(dir.file("in_short.raw"), std::ios::binary) << std::string(3000, '\1');
    }
    // NRRD: 3000 of the 16000 bytes, attached, detached raw and detached gzip; and a gzip
    // stream cut in half. ITK refused them with "Read: Error reading FILE:" and no numbers.
    {
        const std::string head = "NRRD0004\ntype: short\ndimension: 3\nsizes: 20 20 20\n"
                                 "spacings: 1 1 1\nendian: little\n";
        std::ofstream(dir.file("in_short_nrrd.nrrd"), std::ios::binary)
            << head << "encoding: raw\n\n"
            << std::string(3000, '\1');
        std::ofstream(dir.file("in_short_nrrd_raw.nhdr"))
            << head << "encoding: raw\ndata file: in_short_nrrd.raw\n";
        std::ofstream(dir.file("in_short_nrrd.raw"), std::ios::binary) << std::string(3000, '\1');
        std::ofstream(dir.file("in_short_nrrd_gz.nhdr"))
            << head << "encoding: gzip\ndata file: in_short_nrrd.raw.gz\n";
        std::ofstream(dir.file("in_cut_nrrd_gz.nhdr"))
            << head << "encoding: gzip\ndata file: in_cut_nrrd.raw.gz\n";
        for (const auto& [name, bytes] :
            {std::pair<std::string, unsigned>{"in_short_nrrd.raw.gz", 3000},
                {"in_cut_nrrd.raw.gz", 16000}}) {
            gzFile z = gzopen(dir.file(name).c_str(), "wb");
            std::vector<char> noise(bytes);
            for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = char(i * 7919 % 251);
            gzwrite(z, noise.data(), bytes);
            gzclose(z);
        }
        fs::resize_file(
            dir.file("in_cut_nrrd.raw.gz"), fs::file_size(dir.file("in_cut_nrrd.raw.gz")) / 2);
    }
    // A MetaImage of 20 slice files by a pattern, the 8th short (ITK meshed it, exit 0), and the
    // same with the 8th missing.
    for (const std::string name : {"in_short_slices", "in_missing_slice"}) {
        std::ofstream(dir.file(name + ".mhd"))
            << "ObjectType = Image\nNDims = 3\nDimSize = 20 20 20\nElementType = MET_SHORT\n"
               "ElementDataFile = "
            << name << "_%02d.raw 1 20 1\n";
        for (int z = 1; z <= 20; ++z) {
            if (z == 8 && name == "in_missing_slice") continue;
            char file[64];
            std::snprintf(file, sizeof file, "%s_%02d.raw", name.c_str(), z);
            std::ofstream(dir.file(file), std::ios::binary)
                << std::string(z == 8 ? 500 : 800, '\1');
        }
    }
    // A compressed MetaImage (writeImage compresses) cut in half.
    writeImage(dir.file("in_short_z.mha"), good);
    fs::resize_file(dir.file("in_short_z.mha"), fs::file_size(dir.file("in_short_z.mha")) / 2);
    // x.nii.gz beside x.nii: ITK's reader reads x.nii, whichever name it is given.
    writeImage(dir.file("in_twin.nii.gz"), good);
    fs::copy_file(dir.file("in_good.nii"), dir.file("in_twin.nii"));
    DenseImage withNan = good;
    withNan.values[123] = std::nanf("");
    writeImage(dir.file("in_nan_values.nii.gz"), withNan);
    {
        auto img2 = itk::Image<float, 2>::New();
        itk::Image<float, 2>::SizeType s2;
        s2[0] = 8, s2[1] = 8;
        img2->SetRegions(s2);
        img2->Allocate(true);
        auto w2 = itk::ImageFileWriter<itk::Image<float, 2>>::New();
        w2->SetFileName(dir.file("in_2d.nii"));
        w2->SetInput(img2);
        w2->Update();
        auto img4 = itk::Image<float, 4>::New();
        itk::Image<float, 4>::SizeType s4;
        s4[0] = 4, s4[1] = 4, s4[2] = 4, s4[3] = 3;
        img4->SetRegions(s4);
        img4->Allocate(true);
        auto w4 = itk::ImageFileWriter<itk::Image<float, 4>>::New();
        w4->SetFileName(dir.file("in_4d.nii"));
        w4->SetInput(img4);
        w4->Update();
    }
    fs::create_directory(dir.file("in_empty_dir"));

    std::vector<BrokenCase> cases = {
        {"in_missing.nii.gz", "", EXIT_INPUT, "no such file"},
        {"in_unknown.xyz", "", EXIT_INPUT, "unknown"},
        {"in_truncated.nii", "", EXIT_INPUT, "in_truncated.nii"},
        {"in_huge.nii", "", EXIT_INPUT, "GiB"},
        {"in_zero_spacing.nii", "", EXIT_INPUT, "spacing"},
        {"in_nan_spacing.nii", "", EXIT_INPUT, "spacing"},
        {"in_far_offset.nii", "", EXIT_INPUT, "impossibly large"},
        {"in_negative_offset.nii", "", EXIT_INPUT, "impossibly large"},
        {"in_no_magic.nii", "", EXIT_INPUT, "lacks the magic 'n+1'"},
        {"in_nifti2.nii", "", EXIT_INPUT, "is a NIfTI-2 file"},
        {"in_nan_sform.nii", "", EXIT_INPUT, "orientation"},
        {"in_nan_sform_bad_size.nii", "", EXIT_INPUT, "orientation"},
        {"in_bitpix_lies.nii", "", EXIT_INPUT, "truncated"},
        {"in_negative_dim.nii", "", EXIT_INPUT, "truncated"},
        {"in_negative_spacing.mha", "", EXIT_INPUT, "spacing"},
        {"in_nan_values.nii.gz", "", EXIT_INPUT, "NaN"},
        {"in_twin.nii.gz", "", EXIT_INPUT, "in_twin.nii lies beside it"},
        {"in_2d.nii", "", EXIT_INPUT, "2D"},
        {"in_4d.nii", "", EXIT_INPUT, "4D"},
        {"in_empty_dir", "", EXIT_INPUT, "empty"},
        {"in_short.mhd", "", EXIT_INPUT, "needs 16000 bytes of data, it holds 3000"},
        {"in_short_z.mha", "", EXIT_INPUT, "the compressed data inflate to"},
        {"in_key_twice.mha", "", EXIT_INPUT, "is not a MetaImage header: DimSize is given twice"},
        {"in_unknown_type.mha", "", EXIT_INPUT, "ElementType MET_FOO is not a MetaIO type"},
        {"in_nul_line.mha", "", EXIT_INPUT, "a line holds a control character"},
        {"in_cr_in_line.mha", "", EXIT_INPUT, "a line holds a control character"},
        {"in_text_voxels.mha", "", EXIT_INPUT, "its voxels are text (BinaryData = False)"},
        {"in_long_key.mha", "", EXIT_INPUT,
            "is not a MetaImage header: a line is not 'Key = Value'"},
        {"in_short_slices.mhd", "", EXIT_INPUT,
            "its data file in_short_slices_08.raw: truncated: DimSize 20 20 20 of MET_SHORT in 20 "
            "files needs 800 bytes of data a file, it holds 500"},
        {"in_missing_slice.mhd", "", EXIT_INPUT,
            "its data file in_missing_slice_08.raw cannot be read"},
        {"in_short_nrrd.nrrd", "", EXIT_INPUT, "need 16000 bytes of data, it holds 3000"},
        {"in_short_nrrd_raw.nhdr", "", EXIT_INPUT,
            "its data file in_short_nrrd.raw: truncated: sizes 20 20 20 of short need 16000 bytes "
            "of data, it holds 3000"},
        {"in_short_nrrd_gz.nhdr", "", EXIT_INPUT,
            "need 16000 bytes of data, the gzip data inflate to 3000"},
        {"in_cut_nrrd_gz.nhdr", "", EXIT_INPUT,
            "need 16000 bytes of data, the gzip data inflate to"},
        {"in_good.nii", "--iso 99999", EXIT_EMPTY_MESH, "nothing to mesh"},
        {"in_good.nii", "--iso -99999", EXIT_EMPTY_MESH, "minimum"},
        {"in_good.nii", "--sdf 3", EXIT_USAGE, "sdf"},
    };
    if (const std::string dicom = sharedData("totalseg-ct-dicom/dicom"); !dicom.empty()) {
        fs::create_directory(dir.file("in_gap"));
        std::vector<fs::path> slices;
        for (const auto& e : fs::directory_iterator(dicom)) slices.push_back(e.path());
        std::sort(slices.begin(), slices.end());
        for (std::size_t i = 0; i < slices.size(); ++i) {
            if (i != 9) fs::copy_file(slices[i], dir.path() / "in_gap" / slices[i].filename());
        }
        cases.push_back({"in_gap", "", EXIT_INPUT, "missing"});
        // One slice cut short inside its JPEG 2000 fragment, and the same series decompressed
        // with one slice's native pixel data cut short: GDCM read both with warnings only,
        // and ITK failed naming no file ("Failed to change to Implicit Transfer Syntax").
        fs::create_directory(dir.file("in_cut_j2k"));
        fs::create_directory(dir.file("in_cut_native"));
        for (std::size_t i = 0; i < slices.size(); ++i) {
            const fs::path j2k = dir.path() / "in_cut_j2k" / slices[i].filename();
            const fs::path native = dir.path() / "in_cut_native" / slices[i].filename();
            fs::copy_file(slices[i], j2k);
            decompressDicom(slices[i].string(), native.string());
            if (i == 4) {
                fs::resize_file(j2k, fs::file_size(j2k) - 20000);
                fs::resize_file(native, fs::file_size(native) - 20000);
            }
        }
        // A DICOM file named .mha: ITK chose GDCM by its bytes (fuzz finding).
        fs::copy_file(slices[0], dir.file("in_dicom_named.mha"));
        cases.push_back({"in_dicom_named.mha", "", EXIT_INPUT, "is not a MetaImage"});
        cases.push_back({"in_cut_j2k", "", EXIT_INPUT,
            "truncated: its compressed pixel data (1.2.840.10008.1.2.4.90) fragment 1 need"});
        cases.push_back({"in_cut_native", "", EXIT_INPUT,
            "truncated: its pixel data (512 rows x 512 columns x 16 bits) need 524288 bytes, the "
            "file holds 504288"});
    }
    for (const auto& c : cases) {
        const auto r = runCommand(
            cliPath() + " mesh " + c.name + " " + c.args + " -o out.inp --report out.json",
            dir.path().string());
        if (std::getenv("VDBMESH_SHOW_ERRORS")) std::cout << r.exitCode << " " << r.err;
        EXPECT_EQ(r.exitCode, c.exitCode) << c.name << " " << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
        if (c.exitCode == EXIT_INPUT) {
            EXPECT_NE(r.err.find(c.name), std::string::npos) << c.name << ": " << r.err;
        }
        EXPECT_EQ(visibleFiles(dir, "in_"), 0u) << c.name << " left output behind";
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer's shadow memory alone exceeds the bound
        EXPECT_LT(r.maxRssKb / 1024, 200) << c.name << ": peak RSS, MiB";
#endif
    }

    // --allow-empty turns the empty mesh into success.
    const auto empty =
        runCommand(cliPath() + " mesh in_good.nii --iso 99999 --allow-empty -o out.inp -q",
            dir.path().string());
    EXPECT_EQ(empty.exitCode, 0) << empty.err;
    EXPECT_TRUE(fs::exists(dir.file("out.inp")));
    // An output path that cannot be written fails before any work.
    const auto unwritable = runCommand(
        cliPath() + " mesh in_good.nii --iso 500 -o /nonexistent-dir/out.inp", dir.path().string());
    EXPECT_EQ(unwritable.exitCode, EXIT_OUTPUT) << unwritable.err;
    EXPECT_NE(unwritable.err.find("/nonexistent-dir/out.inp"), std::string::npos) << unwritable.err;
    if (fs::exists(dir.file("in_gap"))) {
        // --resample fills the gap by interpolation: 20 uniform slices at 2 mm again.
        const auto r = runCommand(
            cliPath() + " mesh in_gap --resample --iso 400 -o gap.inp --report gap.json -q",
            dir.path().string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(dir.file("gap.json"));
        std::stringstream json;
        json << in.rdbuf();
        EXPECT_NE(json.str().find("resampled"), std::string::npos);
        EXPECT_NE(json.str().find("20\n"), std::string::npos) << json.str().substr(0, 400);
        fs::remove(dir.file("gap.inp"));
        fs::remove(dir.file("gap.json"));
        // The check refuses no whole file: the series decompressed whole meshes to the same
        // nodes and elements as the JPEG 2000 original.
        const std::string dicom = sharedData("totalseg-ct-dicom/dicom");
        fs::create_directory(dir.file("in_native_whole"));
        for (const auto& e : fs::directory_iterator(dicom))
            decompressDicom(
                e.path().string(), (dir.path() / "in_native_whole" / e.path().filename()).string());
        for (const std::string& input : {std::string("in_native_whole"), "'" + dicom + "'"}) {
            const auto whole = runCommand(cliPath() + " mesh " + input +
                    " --iso 400 --relax 0 --no-quality -q -o " +
                    (input == "in_native_whole" ? "native.inp" : "j2k.inp"),
                dir.path().string());
            EXPECT_EQ(whole.exitCode, 0) << input << ": " << whole.err;
        }
        auto body = [&](const std::string& file) {
            const std::string bytes = readBytes(dir.file(file));
            return bytes.substr(std::min(bytes.size(), bytes.find("*NODE")));
        };
        EXPECT_GT(body("native.inp").size(), 1000u);
        EXPECT_EQ(body("native.inp"), body("j2k.inp"));
    }
}

}  // namespace
}  // namespace vdbmesh::test
