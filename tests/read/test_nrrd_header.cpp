// NRRD headers as teem defines them, read by vdbmesh: data file lists and numbered patterns,
// line and byte skips, either byte order, raw and gzip; a header it cannot trust is refused with
// the reason.
#include "read/nrrd_header.h"
#include "read/nrrd_slices.h"

#include "support/temp_dir.h"

#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <fstream>

namespace vdbmesh::test {
namespace {

const std::string kHead = "NRRD0005\ntype: int16\ndimension: 3\nsizes: 3 2 2\n";

// 12 int16 values 1..12 as big-endian bytes.
std::string
bigEndianValues(int first, int count)
{
    std::string bytes;
    for (int v = first; v < first + count; ++v) {
        bytes += char(v >> 8);
        bytes += char(v & 0xff);
    }
    return bytes;
}

std::vector<float>
readAll(const std::string& path)
{
    const auto header = detail::readNrrdHeader(path);
    EXPECT_TRUE(header) << path;
    if (!header) return {};
    detail::checkNrrdData(path, *header);
    detail::NrrdSliceReader reader(path, *header);
    EXPECT_TRUE(reader.convertible());
    std::vector<float> values(12);
    reader.readSlice(values.data());
    reader.readSlice(values.data() + 6);
    return values;
}

const std::vector<float> kOneToTwelve{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};

TEST(NrrdHeader, NumberedFilesWithLineAndByteSkipsInBigEndian)
{
    TempDir dir;
    std::ofstream(dir.file("n.nhdr")) << kHead
                                      << "endian: big\nencoding: raw\nline skip: 1\nbyte skip: 2\n"
                                         "data file: slice_%03d.raw 10 12 2\n";
    std::ofstream(dir.file("slice_010.raw"), std::ios::binary) << "a line\n"
                                                               << "xx" << bigEndianValues(1, 6);
    std::ofstream(dir.file("slice_012.raw"), std::ios::binary) << "another\n"
                                                               << "yy" << bigEndianValues(7, 6);
    const auto header = detail::readNrrdHeader(dir.file("n.nhdr"));
    ASSERT_TRUE(header);
    ASSERT_EQ(header->dataFiles.size(), 2u);
    EXPECT_EQ(header->dataFiles[1], dir.file("slice_012.raw"));
    EXPECT_EQ(readAll(dir.file("n.nhdr")), kOneToTwelve);
}

TEST(NrrdHeader, ListedFilesAndAByteSkipOfMinusOne)
{
    TempDir dir;
    std::ofstream(dir.file("l.nhdr")) << kHead
                                      << "endian: big\nencoding: raw\nbyte skip: -1\n"
                                         "data file: LIST\nfirst.raw\nsecond.raw\n";
    std::ofstream(dir.file("first.raw"), std::ios::binary)
        << "junk before" << bigEndianValues(1, 6);
    std::ofstream(dir.file("second.raw"), std::ios::binary) << bigEndianValues(7, 6);
    EXPECT_EQ(readAll(dir.file("l.nhdr")), kOneToTwelve);
}

TEST(NrrdHeader, AttachedGzipSkipsItsByteSkipAfterInflating)
{
    TempDir dir;
    const std::string head = kHead + "endian: big\nencoding: gzip\nbyte skip: 3\n\n";
    std::ofstream(dir.file("a.nrrd"), std::ios::binary) << head;
    {
        gzFile z = gzopen(dir.file("a.nrrd").c_str(), "ab");
        const std::string data = "abc" + bigEndianValues(1, 12);
        gzwrite(z, data.data(), unsigned(data.size()));
        gzclose(z);
    }
    EXPECT_EQ(readAll(dir.file("a.nrrd")), kOneToTwelve);
}

TEST(NrrdHeader, AHeaderItCannotTrustIsRefusedWithTheReason)
{
    TempDir dir;
    for (const std::string pattern : {"slice_%s 1 2 1", "slice_%d_%d 1 2 1", "slice_%n 1 2 1",
             "slice_%999999999d 1 2 1", "slice_%d -9223372036854775807 9223372036854775807 1",
             "slice_%d 3 2 6", "slice_%d 2 3 -1", "slice_%d 1 2 0"}) {
        std::ofstream(dir.file("p.nhdr"))
            << kHead << "encoding: raw\ndata file: " << pattern << "\n";
        std::string problem;
        EXPECT_FALSE(detail::readNrrdHeader(dir.file("p.nhdr"), &problem)) << pattern;
        EXPECT_EQ(problem, "its 'data file' field cannot be read") << pattern;
    }
    std::ofstream(dir.file("m.nhdr")) << "not a NRRD\n";
    std::string problem;
    EXPECT_FALSE(detail::readNrrdHeader(dir.file("m.nhdr"), &problem));
    EXPECT_EQ(problem, "its first line is not NRRD000N");
    std::ofstream(dir.file("g.nrrd"), std::ios::binary) << kHead
                                                        << "gar\x01"
                                                           "bage\n";
    EXPECT_FALSE(detail::readNrrdHeader(dir.file("g.nrrd"), &problem));
    EXPECT_EQ(problem, "'gar?bage' is not 'field: value'");
    // What teem refuses (and leaks on, inside ITK): an unknown encoding, no endian for 16 bits.
    std::ofstream(dir.file("e.nhdr")) << kHead << "endian: big\nencoding: raW\ndata file: x\n";
    EXPECT_FALSE(detail::readNrrdHeader(dir.file("e.nhdr"), &problem));
    EXPECT_EQ(problem, "its 'encoding' field cannot be read");
    std::ofstream(dir.file("b.nhdr")) << kHead << "encoding: raw\ndata file: x\n";
    EXPECT_FALSE(detail::readNrrdHeader(dir.file("b.nhdr"), &problem));
    EXPECT_EQ(problem, "it needs an endian for int16 data");
    std::ofstream(dir.file("t.nhdr")) << kHead << "endian: big\nencoding: raw\ndimension: 3\n";
    EXPECT_FALSE(detail::readNrrdHeader(dir.file("t.nhdr"), &problem));
    EXPECT_EQ(problem, "its 'dimension' field is given twice");
    std::ofstream(dir.file("n.nhdr")) << "NRRD0004\ntype: int16\ndimension: 3!space: x\n";
    EXPECT_FALSE(detail::readNrrdHeader(dir.file("n.nhdr"), &problem));
    EXPECT_EQ(problem, "its 'dimension' field cannot be read");
}

// Hex and text data are counted too (teem refuses short or foreign ones, and leaked inside
// ITK: fuzz finding); bzip2, which ITK 5.2's NRRD reader lacks, is refused with the way out.
TEST(NrrdHeader, HexAndTextDataAreCountedAndBzip2IsRefused)
{
    TempDir dir;
    auto check = [&](const std::string& encoding, const std::string& data) -> std::string {
        std::ofstream(dir.file("t.nrrd"), std::ios::binary)
            << kHead << "endian: little\nencoding: " << encoding << "\n\n"
            << data;
        const auto header = detail::readNrrdHeader(dir.file("t.nrrd"));
        if (!header) return "unreadable header";
        try {
            detail::checkNrrdData(dir.file("t.nrrd"), *header);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(check("text", "1 2 3 4 5 6\n7,8,9,10,11,-12e0\n"), "");
    EXPECT_NE(
        check("text", "1 2 3 4 5 6 7").find("need 12 numbers, it holds 7"), std::string::npos);
    EXPECT_NE(
        check("ascii", "1 2 3 x 5 6 7 8 9 10 11 12").find("is not a number"), std::string::npos);
    EXPECT_EQ(check("hex", std::string(48, 'a')), "");
    EXPECT_NE(check("hex", std::string(40, 'F')).find("need 48 hex digits, it holds 40"),
        std::string::npos);
    EXPECT_NE(check("hex", std::string(47, '0') + "g").find("not a hex digit"), std::string::npos);
    EXPECT_NE(check("bzip2", "BZh").find("recompress them with gzip"), std::string::npos);
}

TEST(NrrdHeader, DataThatCannotBeSplitEvenlyIsRefused)
{
    TempDir dir;
    std::ofstream(dir.file("u.nhdr"))
        << kHead << "endian: big\nencoding: raw\ndata file: LIST\na\nb\nc\nd\ne\n";
    const auto header = detail::readNrrdHeader(dir.file("u.nhdr"));
    ASSERT_TRUE(header);
    EXPECT_THROW(detail::checkNrrdData(dir.file("u.nhdr"), *header), InputError);
}

TEST(NrrdHeader, SpacingsBesideASpaceGiveAxisAlignedGeometry)
{
    detail::NrrdHeader h;
    h.space = "right-anterior-superior";
    h.spacings = {0.5, 0.5, 2};
    h.spaceOrigin = std::array<double, 3>{10, 20, 30};
    ASSERT_TRUE(detail::itkRefusesSpacing(h));
    std::string note;
    const auto g = detail::nrrdGeometry("ras.nhdr", h, note);
    // RAS turned to ITK's LPS: x and y change sign.
    EXPECT_EQ(g.direction, (std::array<double, 9>{-1, 0, 0, 0, -1, 0, 0, 0, 1}));
    EXPECT_EQ(g.origin, (std::array<double, 3>{-10, -20, 30}));
    EXPECT_EQ(g.spacing, (std::array<double, 3>{0.5, 0.5, 2}));
    EXPECT_NE(note.find("`spacings` with `space: right-anterior-superior`"), std::string::npos);
    h.spacings[1] = NAN;
    EXPECT_THROW(detail::nrrdGeometry("nan.nhdr", h, note), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
