// DICOM series through GDCM (dicom_series.h), on the shared 20-slice CT series: the listing,
// the read by number, a missing slice refused naming the gap unless resampled, an empty folder.
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/dicom_series.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace vdbmesh::test {
namespace {

namespace fs = std::filesystem;

TEST(DicomSeries, ListReadAndAMissingSlice)
{
    VDBMESH_REQUIRE_SHARED(dicom, "totalseg-ct-dicom/dicom");
    silenceReaderWarnings();  // the gap below is reported by the reader itself
    const auto series = listDicomSeries(dicom);
    ASSERT_EQ(series.size(), 1u);
    const DicomSeriesInfo& s = series.front();
    EXPECT_EQ(s.files.size(), 20u);
    EXPECT_GT(s.columns, 0);
    EXPECT_GT(s.rows, 0);
    EXPECT_GT(s.sliceSpacing, 0.0);
    std::string uid;
    const DenseImage image = readDicomSeries(dicom, "1", false, &uid);
    // This series has no SeriesInstanceUID: the read names it by its number.
    EXPECT_NE(uid.find(s.uid.empty() ? "#1" : s.uid), std::string::npos) << uid;
    EXPECT_EQ(image.dims, (std::array<int, 3>{s.columns, s.rows, 20}));
    EXPECT_LT(*std::min_element(image.values.begin(), image.values.end()), -500.0f);  // air, HU

    // The same series without its 10th slice (in slice order): a gap.
    TempDir dir;
    for (std::size_t i = 0; i < s.files.size(); ++i) {
        if (i == 9) continue;
        fs::copy_file(s.files[i], dir.path() / fs::path(s.files[i]).filename());
    }
    try {
        readDicomSeries(dir.path().string(), "", false, nullptr);
        FAIL() << "a series with a missing slice was read";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(dir.path().string(), 0), 0u) << e.what();
    }
    const DenseImage resampled = readDicomSeries(dir.path().string(), "", true, nullptr);
    EXPECT_EQ(resampled.dims[2], 20);  // back on the median spacing
    fs::create_directory(dir.file("empty"));
    EXPECT_THROW(listDicomSeries(dir.file("empty")), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
