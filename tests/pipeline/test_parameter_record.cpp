// The parameters as data (parameter_record.h): every field written and read back exactly, the
// record holding what changes the mesh and nothing else, its heading lines, the job digest,
// and a report read back as the job it recorded.
#include "support/temp_dir.h"

#include "vdbmesh/pipeline/parameter_record.h"
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

#include <fstream>

namespace vdbmesh::test {
namespace {

// Every field away from its default (and doubles that do not print short).
PipelineParams
unusualParams()
{
    PipelineParams p;
    p.threads = 3;
    p.read.series = "2";
    p.read.resampleSlices = true;
    p.read.streaming = false;
    p.prepare.iso = 0.1 + 0.2;
    p.prepare.roiIndex = std::array<int, 6>{1, 2, 3, 40, 50, 60};
    p.prepare.roiMm = std::array<double, 6>{-1.5, 2, 3, 4, 5, 6.25};
    p.prepare.voxelSizeMm = std::array<double, 3>{0.3, 0.4, 1.0 / 3};
    p.prepare.smoothSigmaMm = 0.7;
    p.prepare.labelsFile = "labels \"odd\".nii";
    p.prepare.labels = {"L4", "22"};
    p.prepare.labelNamesFile = "names.txt";
    p.prepare.hysteresisLow = 120;
    p.prepare.keepLargest = true;
    p.prepare.seeds = {{1, 2, 3}, {-4, 5.5, 6}};
    p.prepare.minVolumeMm3 = 12.5;
    p.prepare.islandVoxels = 3;
    p.prepare.islandFraction = 0.25;
    p.prepare.fillCavities = true;
    p.prepare.closeVoxels = 2;
    p.prepare.openVoxels = 1;
    p.mesh.sdf = 0.3;
    p.mesh.mode = ElementMode::HEX_PYRAMID_TET;
    p.mesh.order = 2;
    p.mesh.maxMemoryBytes = 123456789;
    p.mesh.allowEmpty = true;
    p.mesh.slabs = 3;
    p.improve.warpAlpha = 0.2;
    p.improve.relaxPasses = 5;
    p.improve.relaxShift = 0.05;
    p.fe.axis = {1, 0, 0};
    p.fe.bandMm = 2;
    p.fe.material = std::array<double, 2>{12000, 0.25};
    p.fe.boneMaterials = true;
    p.fe.bone = {0.1, 0.002, 5000, 1.7, 2, 0.31, 7, true};
    p.fe.labelMaterials = {{"L4", {9000, 0.3}}, {"23", {100, 0.45}}};
    p.fe.loadCase = LoadCase::TORSION;
    p.fe.displacementMm = 0.5;
    p.fe.angleDeg = 3;
    p.fe.plates = true;
    p.fe.solver = CcxSolver::ITERATIVE_SCALING;
    p.quality.measure = false;
    p.output.dialect = InpDialect::CALCULIX;
    p.output.ras = true;
    p.output.compress = true;
    p.output.gridsPath = "g.vdb";
    return p;
}

TEST(ParameterRecord, EveryFieldReadsBackExactly)
{
    const PipelineParams unusual = unusualParams();
    const nlohmann::json values = parameterValues(unusual);
    // Every path, in the rules' order, and each away from its default.
    ASSERT_EQ(values.size(), parameterRules().size());
    for (const auto& rule : parameterRules()) {
        const std::string path(rule.path);
        ASSERT_TRUE(values.contains(path)) << path;
        EXPECT_TRUE(isParameterSet(unusual, path)) << path << " kept its default here";
    }
    // Through text, as a report stores it.
    PipelineParams back;
    setParameterValues(back, nlohmann::json::parse(values.dump()));
    EXPECT_EQ(parameterValues(back), values);
    EXPECT_EQ(back.prepare.iso, 0.1 + 0.2);
    EXPECT_EQ((*back.prepare.voxelSizeMm)[2], 1.0 / 3);
    // Paths left out keep their value; NaN and an absent optional are null.
    PipelineParams partial = unusual;
    setParameterValues(partial, {{"mesh.sdf", 0.9}, {"prepare.hysteresisLow", nullptr}});
    EXPECT_EQ(partial.mesh.sdf, 0.9);
    EXPECT_TRUE(std::isnan(partial.prepare.hysteresisLow));
    EXPECT_EQ(partial.fe.bone.bins, 7);
}

TEST(ParameterRecord, RefusesWhatIsNotAParameter)
{
    PipelineParams p;
    EXPECT_THROW(setParameterValues(p, {{"mesh.sdff", 1}}), UsageError);
    EXPECT_THROW(setParameterValues(p, {{"mesh.sdf", "one"}}), UsageError);
    EXPECT_THROW(setParameterValues(p, {{"mesh.mode", "hexes"}}), UsageError);
    EXPECT_THROW(setParameterValues(p, nlohmann::json::array()), UsageError);
    try {
        setParameterValues(p, {{"fe.loadCase", "bending"}});
        FAIL() << "an unknown load case was read";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("fe.loadCase"), std::string::npos) << e.what();
    }
}

TEST(ParameterRecord, RecordHoldsWhatChangesTheMeshAndHowItRan)
{
    const PipelineParams unusual = unusualParams();
    const nlohmann::json record = meshParameterRecord(unusual);
    for (const auto& rule : parameterRules()) {
        const std::string path(rule.path);
        EXPECT_EQ(record.contains(path), rule.effect == ParameterEffect::MESH) << path;
    }
    EXPECT_FALSE(record.contains("threads"));
    EXPECT_FALSE(record.contains("mesh.maxMemoryBytes"));
    // The passes as they ran, whatever the default then was.
    PipelineParams defaults;
    EXPECT_EQ(meshParameterRecord(defaults).at("improve.relaxPasses"), kDefaultRelaxPasses);
    defaults.mesh.mode = ElementMode::VOXEL;
    EXPECT_EQ(meshParameterRecord(defaults).at("improve.relaxPasses"), 0);
    // Neutral parameters leave the record as it is.
    PipelineParams threads;
    threads.threads = 7;
    threads.quality.measure = false;
    EXPECT_EQ(meshParameterRecord(threads), meshParameterRecord(PipelineParams{}));

    const std::vector<std::string> lines = recordLines(record, 120);
    ASSERT_GE(lines.size(), 3u);
    std::string joined;
    for (const auto& line : lines) {
        EXPECT_LE(line.size(), 120u) << line;
        EXPECT_EQ(line.rfind("parameters: ", 0), 0u) << line;
        joined += line;
    }
    for (const auto& [path, value] : record.items())
        EXPECT_NE(joined.find(" " + path + "=" + value.dump()), std::string::npos) << path;
}

TEST(ParameterRecord, JobDigestChangesWithInputAndRecord)
{
    const nlohmann::json record = meshParameterRecord(PipelineParams{});
    const std::string a(64, 'a'), b(64, 'b');
    EXPECT_EQ(jobDigest(a, record), jobDigest(a, record));
    EXPECT_EQ(jobDigest(a, record).size(), 64u);
    EXPECT_NE(jobDigest(a, record), jobDigest(b, record));
    PipelineParams other;
    other.mesh.sdf = 0.5;
    EXPECT_NE(jobDigest(a, record), jobDigest(a, meshParameterRecord(other)));
}

TEST(ParameterRecord, ReportReadsBackAsItsJob)
{
    TempDir dir;
    PipelineParams p;
    p.mesh.sdf = 0.4;
    p.prepare.keepLargest = true;
    const nlohmann::json report{{"tool", "vdbmesh"}, {"version", "0.0.9"},
        {"input", {{"path", "L3.nii.gz"}, {"sha256", std::string(64, 'c')}}},
        {"options", {{"output", "L3.inp"}}}, {"parameters", meshParameterRecord(p)}};
    std::ofstream(dir.file("r.json")) << report.dump();
    const RecordedJob job = readRecordedJob(dir.file("r.json"));
    EXPECT_EQ(job.input, "L3.nii.gz");
    EXPECT_EQ(job.output, "L3.inp");
    EXPECT_EQ(job.version, "0.0.9");
    EXPECT_EQ(meshParameterRecord(job.params), meshParameterRecord(p));

    std::ofstream(dir.file("input")) << "abc";
    EXPECT_THROW(checkRecordedInput(job, dir.file("input"), "r.json"), InputError);
    std::ofstream(dir.file("bad.json"))
        << R"({"tool": "vdbmesh", "parameters": {"mesh.sdf": "x"}})";
    EXPECT_THROW(readRecordedJob(dir.file("bad.json")), InputError);
    std::ofstream(dir.file("other.json")) << R"({"counts": {}})";
    EXPECT_THROW(readRecordedJob(dir.file("other.json")), InputError);
    EXPECT_THROW(readRecordedJob(dir.file("missing.json")), InputError);
}

}  // namespace
}  // namespace vdbmesh::test
