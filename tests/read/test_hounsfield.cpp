// The "is it HU?" classifier (hounsfield.h) on what labs feed it: CT with air, a crop with
// soft tissue only, padding outside the field of view; a 0/1 mask, 8-bit grey values, a noise-
// free phantom and the shared density file; and `--bone-materials` refusing what is not HU.
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/read/hounsfield.h"
#include "vdbmesh/read/image_io.h"

#include <gtest/gtest.h>

#include <random>

namespace vdbmesh::test {
namespace {

// `n` values of a normal distribution (mean, sd), then `bone` voxels at 700 HU.
std::vector<float>
tissue(std::size_t n, double mean, double sd, std::size_t bone = 0)
{
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(mean, sd);
    std::vector<float> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(float(std::round(noise(rng))));
    v.insert(v.end(), bone, 700.0f);
    return v;
}

TEST(Hounsfield, CtWithAirOrSoftTissueIsHu)
{
    std::vector<float> ct = tissue(50000, 40, 20, 20000);
    EXPECT_TRUE(classifyHounsfield(ct).hounsfield) << "soft tissue and bone";
    std::vector<float> air = tissue(5000, -1000, 15, 20000);
    const HounsfieldVerdict withAir = classifyHounsfield(air);
    EXPECT_TRUE(withAir.hounsfield);
    EXPECT_NE(withAir.reason.find("air"), std::string::npos) << withAir.reason;
    // Padding outside the field of view at one value far below air does not count.
    ct.insert(ct.end(), 30000, -3024.0f);
    EXPECT_TRUE(classifyHounsfield(ct).hounsfield);
}

TEST(Hounsfield, MasksGreyValuesDensityAndPhantomsAreNot)
{
    std::vector<float> mask(1000, 0.0f);
    std::fill(mask.begin(), mask.begin() + 300, 1.0f);
    EXPECT_EQ(classifyHounsfield(mask).reason, "a mask of two values");
    std::vector<float> grey;
    for (int i = 0; i < 2560; ++i) grey.push_back(float(i % 256));
    EXPECT_FALSE(classifyHounsfield(grey).hounsfield);
    // A noise-free phantom: a constant 0 around bone at 250 and 1000, nothing else near 0.
    std::vector<float> phantom(8000, 0.0f);
    phantom.insert(phantom.end(), 1500, 250.0f);
    phantom.insert(phantom.end(), 500, 1000.0f);
    const HounsfieldVerdict flat = classifyHounsfield(phantom);
    EXPECT_FALSE(flat.hounsfield);
    EXPECT_NE(flat.reason.find("constant background"), std::string::npos) << flat.reason;
    // Values far beyond bone and metal.
    EXPECT_FALSE(classifyHounsfield(tissue(10000, 30000, 3000)).hounsfield);
    EXPECT_FALSE(classifyHounsfield({}).hounsfield);
}

TEST(Hounsfield, SharedScans)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    VDBMESH_REQUIRE_SHARED(density, "spinefe-verse004-l2/sub-verse004_0000_vertebra_21_im.nii.gz");
    VDBMESH_REQUIRE_SHARED(octant, "lhdl-trabecular-octant/octant_derived.nii.gz");
    VDBMESH_REQUIRE_SHARED(mask, "tptbox-l3-ct/sub-ct_seg-vert_label-22_msk.nii.gz");
    EXPECT_TRUE(classifyHounsfield(readImage(ct).values).hounsfield);
    const HounsfieldVerdict calibrated = classifyHounsfield(readImage(density).values);
    EXPECT_FALSE(calibrated.hounsfield) << calibrated.reason;
    EXPECT_FALSE(classifyHounsfield(readImage(octant).values).hounsfield);
    EXPECT_FALSE(classifyHounsfield(readImage(mask).values).hounsfield);
}

TEST(Hounsfield, BoneMaterialsNeedHuOrTheirCalibration)
{
    VDBMESH_REQUIRE_SHARED(density, "spinefe-verse004-l2/sub-verse004_0000_vertebra_21_im.nii.gz");
    TempDir dir;
    const std::string cli = cliPath() + " mesh '" + density + "' --iso 200 --largest -q -o m.inp";
    auto r = runCommand(cli + " --bone-materials", dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--bone-materials needs HU"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--density"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("m.inp")));
    // The calibration given (here: the values are density in mg/cm^3 already).
    r = runCommand(cli + " --bone-materials --density 0,0.001", dir.path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    r = runCommand(cliPath() + " info '" + density + "'", dir.path().string());
    EXPECT_NE(r.out.find("not HU"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace vdbmesh::test
