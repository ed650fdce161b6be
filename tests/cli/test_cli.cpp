// The vdbmesh binary end to end: the README's example, its report, and clear failures that
// leave no partial output.
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

#include "vdbmesh/util/file_hash.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vdbmesh::test {
namespace {

std::size_t
filesIn(const TempDir& dir)
{
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
        if (e.path().filename().string()[0] != '.' ||
            e.path().filename().string().find("partial") != std::string::npos)
            ++n;
    }
    return n;
}

TEST(Cli, PhantomThenMeshWritesAValidMeshAndReport)
{
    TempDir dir;
    const std::string cli = cliPath();
    auto r = runCommand(cli + " phantom vertebra -o v.nii.gz && " + cli +
            " mesh v.nii.gz --iso 150 -o v.inp --report r.json",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("hexes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("transition faces"), std::string::npos) << r.out;
    const ParsedMesh m = readInp(dir.file("v.inp"));
    const InvariantReport check = checkMeshInvariants(m.mesh, true);
    EXPECT_TRUE(check.ok()) << check.firstProblem;
    std::ifstream in(dir.file("r.json"));
    const auto report = nlohmann::json::parse(in);
    EXPECT_EQ(report["counts"]["hexes"].get<std::size_t>(), m.hexes);
    EXPECT_EQ(report["counts"]["tets"].get<std::size_t>(), m.tets);
    EXPECT_EQ(report["counts"]["transition_faces"].get<std::size_t>(), check.transitionFaces);
    EXPECT_EQ(report["counts"]["components"].get<int>(), 1)
        << "the vertebra phantom is one solid at iso 150";
    EXPECT_TRUE(report["timings_s"].contains("emit"));
    // Every number fits CalculiX's 20 characters per field.
    std::istringstream lines(readBytes(dir.file("v.inp")));
    std::string line;
    bool heading = false;
    while (std::getline(lines, line)) {
        if (!line.empty() && line[0] == '*') heading = line.rfind("*HEADING", 0) == 0;
        if (heading || line.empty() || line[0] == '*') continue;  // heading lines are a title
        std::istringstream fields(line);
        std::string field;
        while (std::getline(fields, field, ','))
            ASSERT_LE(field.size(), 21u) << line;  // 20 + the space after a comma
    }
    // The heading names the tool, the input and its hash, the parameters and the job; not the
    // threads.
    ASSERT_GE(m.heading.size(), 4u);
    EXPECT_NE(m.heading[1].find("sha256"), std::string::npos);
    std::string parameters;
    for (const auto& h : m.heading) parameters += h.rfind("parameters: ", 0) == 0 ? h : "";
    EXPECT_NE(parameters.find(" prepare.iso=150.0"), std::string::npos) << parameters;
    EXPECT_EQ(m.heading.back(), "job: " + report["job_digest"].get<std::string>());
    for (const auto& h : m.heading) EXPECT_EQ(h.find("thread"), std::string::npos) << h;
}

// The digest is written into the heading after the mesh (MeshFileOptions::lateText), so both
// formats that take it are checked against the input's SHA-256 worked out here.
TEST(Cli, HeadingAndReportHoldTheInputsSha256)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(runCommand(cli + " phantom vertebra --dims 48,48,40 -q -o v.nii", dir.path().string())
                  .exitCode,
        0);
    const std::string digest = sha256File(dir.file("v.nii"));
    ASSERT_EQ(digest.size(), 64u);
    for (const char* output : {"v.inp", "v.vtu"}) {
        const auto r =
            runCommand(cli + " mesh v.nii --iso 150 -q -o " + output + " --report r.json",
                dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::string bytes = readBytes(dir.file(output));
        const std::string head = bytes.substr(0, 1024);
        EXPECT_NE(head.find("(image file) sha256 " + digest), std::string::npos) << output << ":\n"
                                                                                 << head;
        EXPECT_EQ(head.find('\0'), std::string::npos)
            << output << ": the placeholder is still in the heading";
        std::ifstream in(dir.file("r.json"));
        EXPECT_EQ(nlohmann::json::parse(in)["input"]["sha256"].get<std::string>(), digest)
            << output;
    }
}

TEST(Cli, MissingInputFailsWithOneLineAndNoOutput)
{
    TempDir dir;
    auto r = runCommand(cliPath() + " mesh nothing-here.nii.gz -o out.inp", dir.path().string());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("nothing-here.nii.gz"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

TEST(Cli, CorruptInputFailsWithOneLineAndNoOutput)
{
    TempDir dir;
    {
        std::ofstream bad(dir.file("bad.nii.gz"));
        bad << "this is not a NIfTI file";
    }
    auto r = runCommand(cliPath() + " mesh bad.nii.gz -o out.vtu", dir.path().string());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("bad.nii.gz"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.vtu")));
    EXPECT_EQ(filesIn(dir), 1u) << "only the bad input";
}

TEST(Cli, BadOptionsFailClearly)
{
    TempDir dir;
    const std::string cli = cliPath();
    ASSERT_EQ(
        runCommand(cli + " phantom sphere -o s.nii.gz --dims 16,16,16 -q", dir.path().string())
            .exitCode,
        0);
    for (const char* args :
        {"--sdf 2", "--mode quads", "--iso -5000", "--iso 5000", "--solver cholesky"}) {
        auto r = runCommand(cli + " mesh s.nii.gz -o s.inp " + args, dir.path().string());
        EXPECT_NE(r.exitCode, 0) << args;
        EXPECT_FALSE(r.err.empty()) << args;
        EXPECT_FALSE(std::filesystem::exists(dir.file("s.inp"))) << args;
    }
    auto r = runCommand(cli + " mesh s.nii.gz -o s.obj", dir.path().string());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("s.obj"), std::string::npos) << r.err;
    // A deck without its magnitude (issue 26, item 5): refused before any work, naming the
    // option it needs, instead of a deck whose solve says "stiffness 0 N/mm".
    for (const auto& [deck, needs] :
        {std::pair<const char*, const char*>{"compression", "--displacement"},
            {"torsion", "--angle"}}) {
        r = runCommand(cli + " mesh s.nii.gz -o s.inp --material 15000,0.3 --deck " + deck,
            dir.path().string());
        EXPECT_EQ(r.exitCode, 2) << deck << ": " << r.err;
        EXPECT_NE(r.err.find(needs), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir.file("s.inp")));
    }
}

TEST(Cli, PhantomUncompressedStoresRawVoxelsOrIsRefused)
{
    TempDir dir;
    const std::string cli = cliPath();
    const std::string phantom = cli + " phantom sphere --dims 16,16,16 -q ";
    for (const std::string name : {"a.mhd", "a.nhdr"}) {
        const std::string plain = "plain_" + name, packed = "packed_" + name;
        ASSERT_EQ(
            runCommand(phantom + "--uncompressed -o " + plain, dir.path().string()).exitCode, 0);
        ASSERT_EQ(runCommand(phantom + "-o " + packed, dir.path().string()).exitCode, 0);
        std::ifstream in(dir.file(plain));
        const std::string header((std::istreambuf_iterator<char>(in)), {});
        // 16^3 floats as they are beside the header, against a compressed stream.
        const bool meta = name == "a.mhd";
        EXPECT_NE(header.find(meta ? "CompressedData = False" : "encoding: raw"), std::string::npos)
            << header;
        EXPECT_EQ(std::filesystem::file_size(dir.file("plain_a.raw")), 16u * 16u * 16u * 4u);
        // Both read to the same mesh.
        for (const std::string& input : {plain, packed}) {
            const auto r = runCommand(
                cli + " mesh " + input + " -o " + input + ".inp -q", dir.path().string());
            ASSERT_EQ(r.exitCode, 0) << r.err;
        }
        std::ifstream a(dir.file(plain + ".inp")), b(dir.file(packed + ".inp"));
        std::string ta((std::istreambuf_iterator<char>(a)), {}),
            tb((std::istreambuf_iterator<char>(b)), {});
        // The headings name the inputs; the rest is the same.
        EXPECT_EQ(ta.substr(ta.find("*NODE")), tb.substr(tb.find("*NODE"))) << name;
    }
    const auto r = runCommand(phantom + "--uncompressed -o s.nii.gz", dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--uncompressed"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("s.nii.gz")));
}

TEST(Cli, TrabecularPhantomWritesItsVoxelTypeAndMeshesAtTheIsoItNames)
{
    TempDir dir;
    const std::string cli = cliPath();
    const std::string phantom =
        cli + " phantom trabecular --dims 40,40,40 --spacing 0.025,0.025,0.025 --cell-size 0.5 ";
    auto r = runCommand(phantom + "--type uint8 --noise 10 -o t.nii", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("uint8 voxels"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bone fraction 0.2 above --iso 125"), std::string::npos) << r.out;
    EXPECT_EQ(std::filesystem::file_size(dir.file("t.nii")), 352u + 40u * 40u * 40u);
    r = runCommand(cli + " mesh t.nii --iso 125 -o t.inp --report r.json -q", dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir.file("r.json"));
    EXPECT_EQ(nlohmann::json::parse(in)["counts"]["components"].get<int>(), 1);
    // What cannot be made or stored is refused in one line, and nothing is written.
    for (const std::string& bad : {phantom + "--type int16 -o t.vdb",
             cli + " phantom sphere --dims 8,8,8 --type uint8 -o s.nii",
             cli + " phantom sphere --dims 8,8,8 --bone-fraction 0.2 -o s.nii",
             phantom + "--bone-fraction 0.9 -o u.nii", phantom + "--type int32 -o u.nii"}) {
        r = runCommand(bad, dir.path().string());
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    for (const char* name : {"t.vdb", "s.nii", "u.nii"})
        EXPECT_FALSE(std::filesystem::exists(dir.file(name))) << name;
}

}  // namespace
}  // namespace vdbmesh::test
