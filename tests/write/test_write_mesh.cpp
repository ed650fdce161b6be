// Mesh files by extension (write_mesh.h): Gmsh .msh, STL and PLY read back by an independent
// reader (Debian's meshio) and compared with the .inp and .vtu of the same run (element and
// facet counts, bounding boxes, the volume the surface encloses, the quadratic node order);
// compressed .vtu; a heading given late gives the bytes of one given at once.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/temp_dir.h"
#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/scan.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/write/write_mesh.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vdbmesh::test {
namespace {

const std::string kPython = "/usr/bin/python3";

bool
haveMeshio()
{
    return runCommand(kPython + " -c 'import meshio'", ".").exitCode == 0;
}

#define REQUIRE_MESHIO()                                                                           \
    if (!haveMeshio())                                                                             \
    GTEST_SKIP()                                                                                   \
        << "meshio is not installed (apt-get install python3-meshio; scripts/setup.sh does)"

nlohmann::json
meshioSummary(const TempDir& dir, const std::vector<std::string>& files)
{
    std::string command = kPython + " " VDBMESH_SOURCE_DIR "/tests/support/read_with_meshio.py";
    for (const auto& f : files) command += " " + f;
    const auto r = runCommand(command, dir.path().string());
    if (r.exitCode != 0) throw std::runtime_error("meshio failed: " + r.err);
    return nlohmann::json::parse(r.out);
}

// The element faces listed in the .inp's *SURFACE, NAME=BOUNDARY.
std::size_t
inpBoundaryFaces(const std::string& path)
{
    std::istringstream lines(readBytes(path));
    std::string line;
    bool inside = false;
    std::size_t n = 0;
    while (std::getline(lines, line)) {
        if (!line.empty() && line[0] == '*') {
            inside = line.rfind("*SURFACE, NAME=BOUNDARY,", 0) == 0;
            continue;
        }
        if (inside && !line.empty()) ++n;
    }
    return n;
}

void
expectBoxNear(
    const nlohmann::json& summary, const ParsedMesh& inp, double tolerance, const std::string& what)
{
    for (int a = 0; a < 3; ++a) {
        double lo = 1e300, hi = -1e300;
        for (const auto& p : inp.mesh.nodes) {
            lo = std::min(lo, p[a]);
            hi = std::max(hi, p[a]);
        }
        EXPECT_NEAR(summary["min"][a].get<double>(), lo, tolerance) << what << " axis " << a;
        EXPECT_NEAR(summary["max"][a].get<double>(), hi, tolerance) << what << " axis " << a;
    }
}

class ExchangeFormats : public ::testing::TestWithParam<const char*>
{};

TEST_P(ExchangeFormats, MshStlAndPlyMatchTheInpOfTheSameRun)
{
    REQUIRE_MESHIO();
    TempDir dir;
    const std::string cli = cliPath(), mode = GetParam();
    std::string command = cli + " phantom vertebra --dims 48,48,32 -q -o v.nii.gz";
    for (const char* ext : {"inp", "msh", "stl", "ply"}) {
        command += " && " + cli + " mesh v.nii.gz --iso 150 --mode " + mode + " -q -o v." + ext +
            (std::string(ext) == "inp" ? " --report r.json" : "");
    }
    const auto r = runCommand(command, dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ParsedMesh inp = readInp(dir.file("v.inp"));
    std::ifstream reportFile(dir.file("r.json"));
    const auto report = nlohmann::json::parse(reportFile);
    const auto s = meshioSummary(dir, {"v.msh", "v.stl", "v.ply"});

    const auto& msh = s["v.msh"];
    auto cells = [](const nlohmann::json& summary, const char* type) {
        return summary["cells"].contains(type) ? summary["cells"][type].get<std::size_t>()
                                               : std::size_t(0);
    };
    EXPECT_EQ(cells(msh, "hexahedron"), inp.hexes);
    EXPECT_EQ(cells(msh, "tetra"), inp.tets);
    EXPECT_EQ(cells(msh, "pyramid"), inp.pyramids);
    EXPECT_EQ(msh["points"].get<std::size_t>(), inp.mesh.nodes.size());
    expectBoxNear(msh, inp, 1e-12, "msh");

    // The surface: one PLY face per boundary face of the .inp; STL has triangles only, so a
    // voxel mesh's quads are two each. Both enclose the mesh's volume, faces pointing out.
    const std::size_t faces = inpBoundaryFaces(dir.file("v.inp"));
    ASSERT_GT(faces, 0u);
    const bool quads = mode == std::string("voxel");
    const auto& ply = s["v.ply"];
    const auto& stl = s["v.stl"];
    EXPECT_EQ(cells(ply, quads ? "quad" : "triangle"), faces);
    EXPECT_EQ(cells(stl, "triangle"), quads ? 2 * faces : faces);
    expectBoxNear(ply, inp, 1e-12, "ply");
    expectBoxNear(stl, inp, 1e-4, "stl (float coordinates)");
    const double volume = report["quality"]["volume_mm3"].get<double>();
    ASSERT_GT(volume, 0);
    EXPECT_NEAR(ply["enclosed_volume"].get<double>(), volume, 1e-9 * volume);
    EXPECT_NEAR(stl["enclosed_volume"].get<double>(), volume, 1e-5 * volume);
}

INSTANTIATE_TEST_SUITE_P(Modes, ExchangeFormats,
    ::testing::Values("hex-tet", "hex-pyramid-tet", "tet", "voxel"), [](const auto& info) {
        std::string name = info.param;
        for (char& c : name)
            if (c == '-') c = '_';
        return name;
    });

// meshio turns Gmsh's node order into VTK's: the same connectivity as our .vtu, element for
// element, proves the quadratic hexes' and tets' mid-edge nodes are where Gmsh expects them,
// and the linear pyramids' apex. (Debian's meshio cannot hold a 13-node pyramid, so the
// quadratic pyramid's order rests on write_gmsh.cpp's table alone.)
TEST(ExchangeFormatsOrder, QuadraticMshHasTheVtuConnectivity)
{
    REQUIRE_MESHIO();
    TempDir dir;
    const std::string cli = cliPath();
    std::string command = cli + " phantom vertebra --dims 40,40,28 -q -o v.nii.gz";
    for (const char* ext : {"vtu", "msh"}) {
        command +=
            " && " + cli + " mesh v.nii.gz --iso 150 --mode hex-tet --order 2 -q -o q." + ext;
        command += " && " + cli + " mesh v.nii.gz --iso 150 --mode hex-pyramid-tet -q -o l." + ext;
    }
    const auto r = runCommand(command, dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto s = meshioSummary(dir, {"q.vtu", "q.msh", "l.vtu", "l.msh"});
    for (const char* stem : {"q", "l"}) {
        const auto& vtu = s[std::string(stem) + ".vtu"]["connectivity_sha1"];
        const auto& msh = s[std::string(stem) + ".msh"]["connectivity_sha1"];
        EXPECT_EQ(vtu.size(), stem == std::string("q") ? 2u : 3u)
            << stem << ": hexes, tets (and pyramids)";
        EXPECT_EQ(msh, vtu) << stem;
    }
}

// --compress: the zlib-compressed .vtu holds what the raw one does (for meshio, and for our
// own reader behind `vdbmesh quality`), in fewer bytes; a damaged one fails in one line.
TEST(CompressedVtu, HoldsWhatTheRawOneHolds)
{
    REQUIRE_MESHIO();
    TempDir dir;
    const std::string cli = cliPath();
    const auto r = runCommand(cli + " phantom vertebra --dims 48,48,32 -q -o v.nii.gz && " + cli +
            " mesh v.nii.gz --iso 150 -q -o raw.vtu && " + cli +
            " mesh v.nii.gz --iso 150 -q -o zip.vtu --compress --threads 1 && " + cli +
            " mesh v.nii.gz --iso 150 -q -o zip2.vtu --compress --threads 2 && " + cli +
            " quality raw.vtu -q --report raw.json && " + cli +
            " quality zip.vtu -q --report zip.json",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto s = meshioSummary(dir, {"raw.vtu", "zip.vtu"});
    EXPECT_EQ(s["zip.vtu"], s["raw.vtu"]);
    const std::string zipped = readBytes(dir.file("zip.vtu"));
    EXPECT_LT(zipped.size(), readBytes(dir.file("raw.vtu")).size() / 2);
    EXPECT_EQ(zipped, readBytes(dir.file("zip2.vtu"))) << "the bytes depend on the thread count";
    std::ifstream rawReport(dir.file("raw.json")), zipReport(dir.file("zip.json"));
    EXPECT_EQ(
        nlohmann::json::parse(zipReport)["quality"], nlohmann::json::parse(rawReport)["quality"]);

    // Damage the middle of the compressed data.
    std::string damaged = zipped;
    for (std::size_t i = damaged.size() / 2; i < damaged.size() / 2 + 64; ++i)
        damaged[i] = char(damaged[i] ^ 0x5a);
    std::ofstream(dir.file("bad.vtu"), std::ios::binary) << damaged;
    const auto bad = runCommand(cli + " quality bad.vtu", dir.path().string());
    EXPECT_EQ(bad.exitCode, 3) << bad.err;
    EXPECT_NE(bad.err.find("bad.vtu"), std::string::npos) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    const auto notVtu =
        runCommand(cli + " mesh v.nii.gz --iso 150 -q -o x.inp --compress", dir.path().string());
    EXPECT_EQ(notVtu.exitCode, 2);
}

// MeshFileOptions::lateText: the file is the one the text given at once makes, and a late
// text that fails leaves no file behind.
TEST(WriteMesh, LateTextGivesTheBytesOfTheTextGivenAtOnce)
{
    TempDir dir;
    PhantomParams vertebra32;
    vertebra32.dims = {32, 32, 32};
    MeshParams params;
    params.iso = 150;
    const VolumeMesh m = meshScan(denseToScan(makePhantom(vertebra32)), params);
    const std::string text(64, 'c');
    for (const char* ext : {".inp", ".vtu"}) {
        MeshFileOptions atOnce;
        atOnce.heading = {"tool", "input digest " + text, "options"};
        writeMesh(dir.file(std::string("once") + ext), m, atOnce);
        MeshFileOptions late;
        late.heading = {"tool", "input digest " + kLateTextPlaceholder, "options"};
        late.lateText = [&] { return text; };
        writeMesh(dir.file(std::string("late") + ext), m, late);
        EXPECT_TRUE(readBytes(dir.file(std::string("once") + ext)) ==
            readBytes(dir.file(std::string("late") + ext)))
            << ext;

        late.lateText = []() -> std::string { throw InputError("the input went away"); };
        EXPECT_THROW(writeMesh(dir.file(std::string("failed") + ext), m, late), InputError);
        EXPECT_FALSE(std::filesystem::exists(dir.file(std::string("failed") + ext))) << ext;
    }
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 4u) << "a temporary was left behind";
    EXPECT_FALSE(takesLateText("x.stl"));
}

}  // namespace
}  // namespace vdbmesh::test
