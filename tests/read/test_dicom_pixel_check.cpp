// The walk of a DICOM file to its pixel data, on files built here byte by byte: implicit and
// explicit VR, a sequence of undefined length before the pixel data, native and encapsulated
// data, whole and cut short.
#include "read/dicom_pixel_check.h"

#include "support/temp_dir.h"

#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace vdbmesh::test {
namespace {

std::string
le16(unsigned v)
{
    return {char(v & 0xff), char((v >> 8) & 0xff)};
}

std::string
le32(std::uint32_t v)
{
    return le16(v & 0xffff) + le16(v >> 16);
}

// An element in implicit VR (tag, 4-byte length) or explicit VR (tag, VR, length).
std::string
element(unsigned group, unsigned number, const std::string& vr, const std::string& value,
    bool explicitVr, std::uint32_t length = 0)
{
    const std::uint32_t n = length ? length : std::uint32_t(value.size());
    std::string e = le16(group) + le16(number);
    if (!explicitVr) return e + le32(n) + value;
    const bool longForm = vr == "OB" || vr == "OW" || vr == "SQ" || vr == "UN";
    return e + vr + (longForm ? le16(0) + le32(n) : le16(n)) + value;
}

// A CT slice of 4 x 4 16-bit pixels: `pixelData` is the whole Pixel Data element.
std::string
dicomFile(const std::string& syntax, bool explicitVr, const std::string& pixelData)
{
    std::string uid = syntax;
    if (uid.size() % 2) uid += '\0';
    std::string f = std::string(128, '\0') + "DICM";
    f += element(0x0002, 0x0010, "UI", uid, true);
    // A referenced-series sequence of undefined length with an item of undefined length.
    const std::string item = le16(0xFFFE) + le16(0xE000) + le32(0xFFFFFFFF) +
        element(0x0008, 0x1150, "UI", "1.2", explicitVr) + le16(0xFFFE) + le16(0xE00D) + le32(0);
    f += element(
        0x0008, 0x1115, "SQ", item + le16(0xFFFE) + le16(0xE0DD) + le32(0), explicitVr, 0xFFFFFFFF);
    f += element(0x0028, 0x0010, "US", le16(4), explicitVr);
    f += element(0x0028, 0x0011, "US", le16(4), explicitVr);
    f += element(0x0028, 0x0100, "US", le16(16), explicitVr);
    return f + pixelData;
}

std::string
refusal(const TempDir& dir, const std::string& bytes)
{
    const std::string path = dir.file("slice.dcm");
    std::ofstream(path, std::ios::binary) << bytes;
    try {
        detail::checkDicomPixelData(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(DicomPixelCheck, NativeDataAreCountedInEitherVr)
{
    TempDir dir;
    for (const bool explicitVr : {false, true}) {
        const std::string syntax = explicitVr ? "1.2.840.10008.1.2.1" : "1.2.840.10008.1.2";
        const std::string whole = element(0x7FE0, 0x0010, "OW", std::string(32, '\1'), explicitVr);
        EXPECT_EQ(refusal(dir, dicomFile(syntax, explicitVr, whole)), "") << syntax;
        const std::string cut = dicomFile(syntax, explicitVr, whole)
                                    .substr(0, dicomFile(syntax, explicitVr, whole).size() - 12);
        EXPECT_NE(refusal(dir, cut).find("truncated: its pixel data (4 rows x 4 columns x 16 "
                                         "bits) need 32 bytes, the file holds 20"),
            std::string::npos)
            << syntax << ": " << refusal(dir, cut);
        // A header that promises fewer bytes than the pixels need is refused too.
        const std::string shortVl =
            element(0x7FE0, 0x0010, "OW", std::string(32, '\1'), explicitVr, 30);
        EXPECT_NE(refusal(dir, dicomFile(syntax, explicitVr, shortVl)).find("holds 30"),
            std::string::npos);
    }
}

TEST(DicomPixelCheck, EncapsulatedFragmentsAreCountedToTheFilesEnd)
{
    TempDir dir;
    const std::string syntax = "1.2.840.10008.1.2.4.90";
    auto itemOf = [](const std::string& bytes) {
        return le16(0xFFFE) + le16(0xE000) + le32(std::uint32_t(bytes.size())) + bytes;
    };
    const std::string fragments =
        itemOf("") + itemOf(std::string(100, '\2')) + itemOf(std::string(60, '\3'));
    const std::string whole = element(
        0x7FE0, 0x0010, "OB", fragments + le16(0xFFFE) + le16(0xE0DD) + le32(0), true, 0xFFFFFFFF);
    EXPECT_EQ(refusal(dir, dicomFile(syntax, true, whole)), "");
    const std::string file = dicomFile(syntax, true, whole);
    EXPECT_NE(refusal(dir, file.substr(0, file.size() - 8 - 20))
                  .find("fragment 2 need 60 bytes, the file holds 40"),
        std::string::npos)
        << refusal(dir, file.substr(0, file.size() - 28));
    EXPECT_NE(refusal(dir, file.substr(0, file.size() - 8)).find("without the sequence delimiter"),
        std::string::npos);
}

TEST(DicomPixelCheck, FilesItCannotFollowAreLeftToGdcm)
{
    TempDir dir;
    EXPECT_EQ(refusal(dir, "not a DICOM file"), "");
    EXPECT_EQ(refusal(dir, std::string(200, '\0')), "");  // no DICM
    // Big endian: not walked.
    EXPECT_EQ(
        refusal(dir,
            dicomFile("1.2.840.10008.1.2.2", true, element(0x7FE0, 0x0010, "OW", "", true, 32))),
        "");
}

}  // namespace
}  // namespace vdbmesh::test
