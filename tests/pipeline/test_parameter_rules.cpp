// The table of parameter relations (parameter_rules.h): one rule per parameter path, relations
// that name real paths, and each kind of refusal: a parameter without what it needs, with what
// it excludes, on an input or an output it does not act on.
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>

namespace vdbmesh::test {
namespace {

// The message of the ParameterError `check` throws, or "" if it throws none.
template<typename Check>
std::string
refusal(Check check)
{
    try {
        check();
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(ParameterRules, OneRuleForEveryParameterPath)
{
    std::vector<std::string_view> paths;
    for (const auto& rule : parameterRules()) {
        paths.push_back(rule.path);
        EXPECT_EQ(parameterRule(rule.path), &rule);
        for (const auto& relation : rule.relations) {
            ASSERT_FALSE(relation.others.empty()) << rule.path;
            for (const auto other : relation.others)
                EXPECT_NE(parameterRule(other), nullptr) << rule.path << " names " << other;
            EXPECT_FALSE(relation.why.empty()) << rule.path;
        }
    }
    std::vector<std::string_view> messagePaths = parameterPaths();
    messagePaths.erase(
        std::remove(messagePaths.begin(), messagePaths.end(), "sweep.sdfs"), messagePaths.end());
    EXPECT_EQ(paths, messagePaths);
    EXPECT_EQ(parameterRule("mesh.sdff"), nullptr);
}

TEST(ParameterRules, NeedsAndConflictsAreRefusedNamingTheOther)
{
    PipelineParams p;
    checkParameterRelations(p);  // the defaults hold together
    p.prepare.labels = {"3"};
    EXPECT_EQ(refusal([&] { checkParameterRelations(p); }),
        "prepare.labels needs prepare.labelsFile: it applies to a label map");
    p.prepare.labelsFile = "labels.nii";
    checkParameterRelations(p);
    p.prepare.smoothSigmaMm = 1;
    EXPECT_NE(refusal([&] {
        checkParameterRelations(p);
    }).find("prepare.smoothSigmaMm cannot be used with prepare.labelsFile"),
        std::string::npos);

    // A value needed: the iterative solvers are CalculiX's.
    PipelineParams deck;
    deck.fe.material = std::array<double, 2>{1e4, 0.3};
    deck.fe.loadCase = LoadCase::COMPRESSION;
    deck.fe.solver = CcxSolver::ITERATIVE_CHOLESKY;
    EXPECT_EQ(refusal([&] { checkParameterRelations(deck); }),
        "fe.solver needs output.dialect calculix: the iterative solvers are CalculiX's");
    deck.output.dialect = InpDialect::CALCULIX;
    checkParameterRelations(deck);
    deck.fe.angleDeg = 2;
    EXPECT_EQ(refusal([&] { checkParameterRelations(deck); }),
        "fe.angleDeg needs fe.loadCase torsion: it is the torsion deck's");
    // A value excluded: no SDF in voxel mode, no shift without passes.
    PipelineParams voxel;
    voxel.mesh.mode = ElementMode::VOXEL;
    checkParameterRelations(voxel);
    voxel.mesh.sdf = 0.5;
    EXPECT_EQ(refusal([&] { checkParameterRelations(voxel); }),
        "mesh.sdf cannot be used with mesh.mode voxel: voxel mode has no cut cells");
    PipelineParams still;
    still.improve.relaxPasses = 0;
    still.improve.relaxShift = 0.05;
    EXPECT_EQ(refusal([&] { checkParameterRelations(still); }),
        "improve.relaxShift cannot be used with improve.relaxPasses 0: there is no relaxation to "
        "limit");
    still.improve.relaxPasses = 2;
    checkParameterRelations(still);
    // One of several will do.
    PipelineParams bone;
    bone.fe.boneMaterials = true;
    bone.fe.loadCase = LoadCase::TORSION;
    checkParameterRelations(bone);
    EXPECT_TRUE(isParameterSet(bone, "fe.loadCase"));
    EXPECT_FALSE(isParameterSet(bone, "fe.material"));
}

TEST(ParameterRules, InputsAndOutputsEachParameterActsOn)
{
    PipelineParams p;
    checkInputParams("grid.vdb", p);
    checkInputParams("scan.nii.gz", p);
    for (const char* out : {"m.inp", "m.vtu", "m.msh", "m.stl", "m.ply"}) checkOutputParams(out, p);
    p.prepare.keepLargest = true;
    EXPECT_EQ(refusal([&] { checkInputParams("grid.vdb", p); }),
        "prepare.keepLargest needs a scan image: grid.vdb is a .vdb grid, which is meshed as it "
        "is");
    checkInputParams("scan.nii.gz", p);
    PipelineParams series;
    series.read.series = "2";
    EXPECT_NE(refusal([&] {
        checkInputParams("scan.nii.gz", series);
    }).find("read.series needs a DICOM series"),
        std::string::npos);

    PipelineParams out;
    out.output.dialect = InpDialect::CALCULIX;
    checkOutputParams("m.inp", out);
    EXPECT_EQ(refusal([&] { checkOutputParams("m.vtu", out); }),
        "output.dialect acts on .inp output only, not on m.vtu");
    out = PipelineParams{};
    out.output.compress = true;
    checkOutputParams("m.vtu", out);
    EXPECT_NE(refusal([&] { checkOutputParams("m.inp", out); }), "");
    out = PipelineParams{};
    out.mesh.order = 2;
    checkOutputParams("m.msh", out);
    EXPECT_NE(refusal([&] { checkOutputParams("m.ply", out); }), "");
}

}  // namespace
}  // namespace vdbmesh::test
