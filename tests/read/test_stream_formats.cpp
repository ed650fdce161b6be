// MetaImage, NRRD and DICOM streamed slice by slice give what ITK's whole-image read gives, in
// every layout vdbmesh's own readers take: attached and detached data, raw and compressed,
// either byte order, header skips, slice files by pattern and by LIST, and a DICOM series
// with rescaled values written in shuffled file order.
#include "support/random_scan.h"
#include "support/shared_data.h"
#include "support/stream_match.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/stream_scan.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <itkGDCMImageIO.h>
#include <itkImageFileReader.h>
#include <itkMetaDataObject.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace vdbmesh::test {
namespace {

namespace fs = std::filesystem;

// Odd sizes: slabs (8 slices) and leaves (8^3) that do not fit evenly.
const std::array<int, 3> kDims{37, 29, 45};

std::string
fileText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void
writeText(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

// `text` with the line that starts with `key` replaced by `line` (with its newline).
std::string
withLine(const std::string& text, const std::string& key, const std::string& line)
{
    const auto at = text.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    const auto end = text.find('\n', at);
    return text.substr(0, at) + line + text.substr(end + 1);
}

// The value of the line that starts with `key` (after the key and one space).
std::string
lineValue(const std::string& text, const std::string& key)
{
    const auto at = text.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    const auto from = at + key.size() + 1;
    return text.substr(from, text.find('\n', at) - from);
}

// `bytes` with every value of `width` bytes reversed: the other byte order.
std::string
swapped(std::string bytes, std::size_t width)
{
    for (std::size_t i = 0; i + width <= bytes.size(); i += width)
        std::reverse(bytes.begin() + long(i), bytes.begin() + long(i + width));
    return bytes;
}

// `data` cut into one file a slice, `name(z)` in `dir`.
template<typename Name>
void
writeSliceFiles(const fs::path& dir, const std::string& data, Name name)
{
    const std::size_t slice = data.size() / std::size_t(kDims[2]);
    for (int z = 0; z < kDims[2]; ++z)
        writeText((dir / name(z)).string(), data.substr(std::size_t(z) * slice, slice));
}

std::string
numbered(const char* pattern, int n)
{
    char name[64];
    std::snprintf(name, sizeof name, pattern, n);
    return name;
}

struct Case
{
    std::string file;
    double iso;
};

void
expectEveryCaseStreams(const std::vector<Case>& cases, const TempDir& dir)
{
    std::size_t variant = 0;
    for (const auto& c : cases) {
        const auto variants = cleanUpVariants(c.iso);
        for (int twice = 0; twice < 2; ++twice, ++variant) {
            const std::size_t v = variant % variants.size();
            expectStreamMatchesDense(
                dir.file(c.file), variants[v], c.file + " variant " + std::to_string(v));
        }
    }
}

TEST(StreamFormats, MetaImageMatchesTheWholeImageRead)
{
    TempDir dir;
    unsigned seed = 11;
    writeRandomScan<short>(dir.file("i16.mha"), kDims, seed++, 1, 0);
    writeRandomScan<float>(dir.file("f32z.mha"), kDims, seed++, 1, 0, true);
    writeRandomScan<double>(dir.file("f64.mhd"), kDims, seed++, 1, 0);
    writeRandomScan<int>(dir.file("i32z.mhd"), kDims, seed++, 1, 0, true);
    writeRandomScan<unsigned short>(dir.file("u16.mhd"), kDims, seed++, 1, -1024);
    writeRandomScan<unsigned char>(dir.file("u8.mha"), kDims, seed++, 8, -1000);
    writeRandomScan<signed char>(dir.file("i8.mha"), kDims, seed++, 16, 0);
    // Layouts ITK writes no example of, made from one detached int16 file.
    writeRandomScan<short>(dir.file("base.mhd"), kDims, seed++, 1, 0);
    const std::string header = fileText(dir.file("base.mhd"));
    const std::string data = fileText(dir.file("base.raw"));
    ASSERT_EQ(data.size(), std::size_t(kDims[0] * kDims[1] * kDims[2]) * 2);
    writeText(dir.file("msb.mhd"),
        withLine(withLine(header, "BinaryDataByteOrderMSB", "BinaryDataByteOrderMSB = True\n"),
            "ElementDataFile", "ElementDataFile = msb.raw\n"));
    writeText(dir.file("msb.raw"), swapped(data, 2));
    writeText(dir.file("skip.mhd"),
        withLine(header, "ElementDataFile", "HeaderSize = 100\nElementDataFile = skip.raw\n"));
    writeText(dir.file("skip.raw"), std::string(100, 'h') + data);
    writeText(dir.file("tail.mhd"),
        withLine(header, "ElementDataFile", "HeaderSize = -1\nElementDataFile = tail.raw\n"));
    writeText(dir.file("tail.raw"), std::string(77, 'h') + data);
    writeText(dir.file("pattern.mhd"),
        withLine(header, "ElementDataFile", "ElementDataFile = pattern_%03d.raw 1 45 1\n"));
    writeSliceFiles(dir.path(), data, [](int z) { return numbered("pattern_%03d.raw", z + 1); });
    std::string list = withLine(header, "ElementDataFile", "ElementDataFile = LIST\n");
    for (int z = 0; z < kDims[2]; ++z) list += numbered("listed_%d.raw", kDims[2] - z) + "\n";
    writeText(dir.file("list.mhd"), list);
    writeSliceFiles(
        dir.path(), data, [](int z) { return numbered("listed_%d.raw", kDims[2] - z); });

    expectEveryCaseStreams(
        {{"i16.mha", 250}, {"f32z.mha", 250}, {"f64.mhd", 250}, {"i32z.mhd", 250},
            {"u16.mhd", 250 + 1024}, {"u8.mha", 156}, {"i8.mha", 15}, {"msb.mhd", 250},
            {"skip.mhd", 250}, {"tail.mhd", 250}, {"pattern.mhd", 250}, {"list.mhd", 250}},
        dir);
}

TEST(StreamFormats, NrrdMatchesTheWholeImageRead)
{
    TempDir dir;
    unsigned seed = 31;
    writeRandomScan<short>(dir.file("i16.nrrd"), kDims, seed++, 1, 0);
    writeRandomScan<float>(dir.file("f32gz.nrrd"), kDims, seed++, 1, 0, true);
    writeRandomScan<double>(dir.file("f64.nhdr"), kDims, seed++, 1, 0);
    writeRandomScan<int>(dir.file("i32gz.nhdr"), kDims, seed++, 1, 0, true);
    writeRandomScan<unsigned short>(dir.file("u16.nrrd"), kDims, seed++, 1, -1024);
    writeRandomScan<unsigned char>(dir.file("u8.nhdr"), kDims, seed++, 8, -1000);
    writeRandomScan<short>(dir.file("base.nhdr"), kDims, seed++, 1, 0);
    const std::string header = fileText(dir.file("base.nhdr"));
    const std::string data = fileText(dir.file("base.raw"));
    ASSERT_EQ(data.size(), std::size_t(kDims[0] * kDims[1] * kDims[2]) * 2);
    writeText(dir.file("big.nhdr"),
        withLine(
            withLine(header, "endian:", "endian: big\n"), "data file:", "data file: big.raw\n"));
    writeText(dir.file("big.raw"), swapped(data, 2));
    writeText(dir.file("skip.nhdr"),
        withLine(header, "data file:", "line skip: 2\nbyte skip: 10\ndata file: skip.raw\n"));
    writeText(dir.file("skip.raw"), "two lines\nof text\n" + std::string(10, 'b') + data);
    writeText(dir.file("tail.nhdr"),
        withLine(header, "data file:", "byte skip: -1\ndata file: tail.raw\n"));
    writeText(dir.file("tail.raw"), std::string(33, 'b') + data);
    writeText(
        dir.file("pattern.nhdr"), withLine(header, "data file:", "data file: pattern.%d 1 45 1\n"));
    writeSliceFiles(dir.path(), data, [](int z) { return numbered("pattern.%d", z + 1); });
    std::string list = withLine(header, "data file:", "data file: LIST\n");
    for (int z = 0; z < kDims[2]; ++z) list += numbered("listed_%02d.raw", z) + "\n";
    writeText(dir.file("list.nhdr"), list);
    writeSliceFiles(dir.path(), data, [](int z) { return numbered("listed_%02d.raw", z); });

    // A one-sample axis off space (`none` in `space directions`), first, between or last: the
    // same voxels, ITK drops the axis.
    const std::string directions = lineValue(header, "space directions:");
    const auto axes = [&](const std::string& sizes, const std::string& spaceDirections,
                          const std::string& kinds) {
        return withLine(withLine(withLine(withLine(header, "dimension:", "dimension: 4\n"),
                                     "sizes:", "sizes: " + sizes + "\n"),
                            "space directions:", "space directions: " + spaceDirections + "\n"),
            "kinds:", "kinds: " + kinds + "\n");
    };
    const std::string d0 = directions.substr(0, directions.find(' '));
    const std::string d12 = directions.substr(directions.find(' ') + 1);
    writeText(dir.file("none_first.nhdr"),
        axes("1 37 29 45", "none " + directions, "list domain domain domain"));
    writeText(dir.file("none_between.nhdr"),
        axes("37 1 29 45", d0 + " none " + d12, "domain list domain domain"));
    writeText(dir.file("none_last.nhdr"),
        axes("37 29 45 1", directions + " none", "domain domain domain list"));

    expectEveryCaseStreams(
        {{"none_first.nhdr", 250}, {"none_between.nhdr", 250}, {"none_last.nhdr", 250},
            {"i16.nrrd", 250}, {"f32gz.nrrd", 250}, {"f64.nhdr", 250}, {"i32gz.nhdr", 250},
            {"u16.nrrd", 250 + 1024}, {"u8.nhdr", 156}, {"big.nhdr", 250}, {"skip.nhdr", 250},
            {"tail.nhdr", 250}, {"pattern.nhdr", 250}, {"list.nhdr", 250}},
        dir);
}

// A CT series as scanners write it: one int16 file a slice, stored values rescaled by
// -1024 to HU, slices tilted out of the axis planes, file names in no spatial order.
void
writeDicomSeries(const fs::path& folder, unsigned seed)
{
    fs::create_directory(folder);
    const TempDir scratch;
    writeRandomScan<short>(scratch.file("volume.mha"), kDims, seed, 1, -1024);
    using Volume = itk::Image<short, 3>;
    auto volume = itk::ImageFileReader<Volume>::New();
    volume->SetFileName(scratch.file("volume.mha"));
    volume->Update();
    const Volume& v = *volume->GetOutput();
    const double c = std::cos(0.2), s = std::sin(0.2);
    Volume::DirectionType direction;  // rows along x, columns tilted 0.2 rad towards z
    direction.SetIdentity();
    direction[1][1] = c, direction[2][1] = s, direction[1][2] = -s, direction[2][2] = c;
    const double spacing[3] = {0.7, 0.8, 1.5};
    for (int z = 0; z < kDims[2]; ++z) {
        auto slice = Volume::New();
        Volume::SizeType size;
        size[0] = itk::SizeValueType(kDims[0]), size[1] = itk::SizeValueType(kDims[1]), size[2] = 1;
        slice->SetRegions(size);
        slice->SetSpacing(spacing);
        slice->SetDirection(direction);
        Volume::PointType origin;
        origin[0] = -12.5, origin[1] = 30 - s * spacing[2] * z,
        origin[2] = -600 + c * spacing[2] * z;
        slice->SetOrigin(origin);
        slice->Allocate();
        const std::size_t plane = std::size_t(kDims[0]) * std::size_t(kDims[1]);
        std::copy_n(
            v.GetBufferPointer() + plane * std::size_t(z), plane, slice->GetBufferPointer());
        auto io = itk::GDCMImageIO::New();
        auto& tags = io->GetMetaDataDictionary();
        itk::EncapsulateMetaData<std::string>(tags, "0008|0016", "1.2.840.10008.5.1.4.1.1.2");
        itk::EncapsulateMetaData<std::string>(tags, "0008|0060", "CT");
        itk::EncapsulateMetaData<std::string>(tags, "0020|000d", "1.2.826.0.1.3680043.2.1125.1");
        itk::EncapsulateMetaData<std::string>(tags, "0020|000e", "1.2.826.0.1.3680043.2.1125.2");
        itk::EncapsulateMetaData<std::string>(tags, "0020|0013", std::to_string(z + 1));
        itk::EncapsulateMetaData<std::string>(tags, "0028|0004", "MONOCHROME2");
        itk::EncapsulateMetaData<std::string>(tags, "0028|1052", "-1024");
        itk::EncapsulateMetaData<std::string>(tags, "0028|1053", "1");
        io->KeepOriginalUIDOn();
        auto writer = itk::ImageFileWriter<Volume>::New();
        writer->SetImageIO(io);
        writer->UseInputMetaDataDictionaryOff();
        writer->SetInput(slice);
        writer->SetFileName((folder / numbered("IM%04d", (z * 17) % kDims[2])).string());
        writer->Update();
    }
}

// The same volume as one multi-frame file, which is read whole (StreamedScan::readWhole).
void
writeMultiFrameDicom(const fs::path& folder, unsigned seed)
{
    fs::create_directory(folder);
    const TempDir scratch;
    writeRandomScan<short>(scratch.file("volume.mha"), kDims, seed, 1, 0);
    using Volume = itk::Image<short, 3>;
    auto volume = itk::ImageFileReader<Volume>::New();
    volume->SetFileName(scratch.file("volume.mha"));
    auto io = itk::GDCMImageIO::New();
    auto& tags = io->GetMetaDataDictionary();
    itk::EncapsulateMetaData<std::string>(tags, "0008|0016", "1.2.840.10008.5.1.4.1.1.2");
    itk::EncapsulateMetaData<std::string>(tags, "0008|0060", "CT");
    itk::EncapsulateMetaData<std::string>(tags, "0028|0004", "MONOCHROME2");
    io->KeepOriginalUIDOn();
    auto writer = itk::ImageFileWriter<Volume>::New();
    writer->SetImageIO(io);
    writer->UseInputMetaDataDictionaryOff();
    writer->SetInput(volume->GetOutput());
    writer->SetFileName((folder / "frames.dcm").string());
    writer->Update();
}

TEST(StreamFormats, DicomSeriesMatchesTheWholeSeriesRead)
{
    TempDir dir;
    writeDicomSeries(dir.path() / "series", 51);
    expectEveryCaseStreams({{"series", 250}}, dir);
    // The series chosen by its number or UID streams as the default choice does.
    const PrepareParams params = cleanUpVariants(250)[0];
    ReadOptions byNumber, byUid, missing;
    byNumber.seriesUid = "1";
    byUid.seriesUid = "1.2.826.0.1.3680043.2.1125.2";
    missing.seriesUid = "2";
    const StreamedScan chosen = streamScan(dir.file("series"), params, {}, byNumber);
    const StreamedScan named = streamScan(dir.file("series"), params, {}, byUid);
    const StreamedScan first = streamScan(dir.file("series"), params);
    EXPECT_EQ(chosen.scan.grid->activeVoxelCount(), first.scan.grid->activeVoxelCount());
    EXPECT_EQ(named.description, first.description);
    EXPECT_THROW(streamScan(dir.file("series"), params, {}, missing), InputError);
    writeMultiFrameDicom(dir.path() / "frames", 52);
    expectStreamMatchesDense(dir.file("frames"), cleanUpVariants(250)[0], "multi-frame file",
        /*bySlices=*/false);
    if (const std::string shared = sharedData("totalseg-ct-dicom/dicom"); !shared.empty()) {
        expectStreamMatchesDense(shared, cleanUpVariants(400)[0], "shared DICOM sample");
    } else {
        std::cout << "[ SKIPPED part ] the shared DICOM sample is absent\n";
    }
}

}  // namespace
}  // namespace vdbmesh::test
