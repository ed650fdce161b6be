// Label maps: the chosen labels meshed as one conforming body, every element in one label's
// set, set volumes matching the labels, and the labels landing where their header says.
#include "support/mesh_files.h"
#include "support/mesh_invariants.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "vdbmesh/prepare/label_names.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/util/errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <set>

namespace vdbmesh::test {
namespace {

double
setVolume(const ParsedMesh& m, const std::vector<int>& elements)
{
    double v = 0;
    const auto& p = m.mesh.nodes;
    for (int e : elements) {
        const auto& el = m.mesh.elements[std::size_t(e)];
        const auto& n = el.nodes;
        if (el.kind == ElementKind::TET) {
            v += tetVolume(p[n[0]], p[n[1]], p[n[2]], p[n[3]]);
        } else if (el.kind == ElementKind::HEX) {
            const int c[8] = {n[0], n[1], n[3], n[2], n[4], n[5], n[7], n[6]};
            const int k[6][4] = {
                {0, 1, 3, 7}, {0, 5, 1, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 6, 4, 7}};
            for (const auto& t : k) v += tetVolume(p[c[t[0]]], p[c[t[1]]], p[c[t[2]]], p[c[t[3]]]);
        } else {
            v += tetVolume(p[n[0]], p[n[1]], p[n[2]], p[n[4]]) +
                tetVolume(p[n[0]], p[n[2]], p[n[3]], p[n[4]]);
        }
    }
    return v;
}

TEST(LabelMaps, TouchingSubregionsAreBondedSetsOfTheRightVolume)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    VDBMESH_REQUIRE_SHARED(sub, "tptbox-l3-ct/sub-ct_seg-subreg_label-22_msk.nii.gz");
    TempDir dir;
    const auto r = runCommand(cliPath() + " mesh '" + ct + "' --labels '" + sub +
            "' --label 41,42,43,44,45,46,47,48,49,50 --mode tet -o m.inp -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ParsedMesh m = readInp(dir.file("m.inp"));
    const InvariantReport check = checkMeshInvariants(m.mesh, false);
    EXPECT_TRUE(check.ok()) << check.firstProblem;

    // Every element in exactly one label's set.
    std::vector<int> owner(m.mesh.elements.size(), 0);
    std::map<int, std::vector<int>> sets;
    for (const auto& [name, elements] : m.elementSets) {
        if (name.rfind("LABEL_", 0) != 0) continue;
        const int label = std::stoi(name.substr(6));
        sets[label] = elements;
        for (int e : elements) ++owner[std::size_t(e)];
    }
    EXPECT_EQ(sets.size(), 10u);
    EXPECT_EQ(std::count(owner.begin(), owner.end(), 1), long(owner.size()))
        << "elements in none or several sets";

    // Voxel counts of each label, read by ITK (its reader is not under test here).
    const DenseImage labels = readImage(sub);
    std::map<int, std::size_t> voxels;
    for (float v : labels.values) ++voxels[int(v)];
    const double voxelVolume = 1.5 * 1.5 * 1.5;
    for (const auto& [label, elements] : sets) {
        if (voxels[label] < 1000) continue;
        const double expected = double(voxels[label]) * voxelVolume;
        EXPECT_NEAR(setVolume(m, elements), expected, 0.05 * expected) << "label " << label;
    }
    // Bonded: every pair of labels that touch across many voxel faces in the label image shares
    // nodes in the mesh (one conforming body, not glued pieces).
    std::map<std::pair<int, int>, std::size_t> touching;
    for (int k = 0; k < labels.dims[2]; ++k)
        for (int j = 0; j < labels.dims[1]; ++j)
            for (int i = 0; i < labels.dims[0]; ++i) {
                const int a = int(labels.values[labels.index(i, j, k)]);
                const int nb[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
                for (const auto& n : nb) {
                    if (n[0] >= labels.dims[0] || n[1] >= labels.dims[1] || n[2] >= labels.dims[2])
                        continue;
                    const int b = int(labels.values[labels.index(n[0], n[1], n[2])]);
                    if (a != b && sets.count(a) && sets.count(b))
                        ++touching[{std::min(a, b), std::max(a, b)}];
                }
            }
    std::map<int, std::set<int>> nodesOf;
    for (const auto& [label, elements] : sets)
        for (int e : elements)
            for (int i = 0; i < m.mesh.elements[std::size_t(e)].nodeCount(); ++i)
                nodesOf[label].insert(m.mesh.elements[std::size_t(e)].nodes[i]);
    std::size_t interfaces = 0;
    for (const auto& [pair, faces] : touching) {
        if (faces < 20) continue;  // a few touching voxels may vanish in the smooth surface
        ++interfaces;
        std::size_t shared = 0;
        for (int n : nodesOf[pair.first]) shared += nodesOf[pair.second].count(n);
        EXPECT_GT(shared, 0u) << "labels " << pair.first << " and " << pair.second << " touch ("
                              << faces << " voxel faces) but share no node";
    }
    EXPECT_GE(interfaces, 5u);
}

TEST(LabelMaps, OneVertebraIsOneComponent)
{
    VDBMESH_REQUIRE_SHARED(ct, "tptbox-l3-ct/sub-ct_label-22_ct.nii.gz");
    VDBMESH_REQUIRE_SHARED(vert, "tptbox-l3-ct/sub-ct_seg-vert_label-22_msk.nii.gz");
    TempDir dir;
    auto r = runCommand(cliPath() + " mesh '" + ct + "' --labels '" + vert +
            "' --label 22 -o l3.inp --report r.json -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir.file("r.json"));
    EXPECT_EQ(nlohmann::json::parse(in)["counts"]["components"].get<int>(), 1);
    // Names from a table: --label takes them, the element set carries them.
    std::ofstream(dir.file("names.txt")) << "# VerSe numbering\n21 L2\n22 L3\n23 L4\n";
    r = runCommand(cliPath() + " mesh '" + ct + "' --labels '" + vert +
            "' --label-names names.txt --label L3,L4 -o named.inp -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ParsedMesh named = readInp(dir.file("named.inp"));
    EXPECT_TRUE(named.elementSets.count("L3") && named.elementSets.count("L4"));
    EXPECT_FALSE(named.elementSets.count("L2"));
    r = runCommand(cliPath() + " mesh '" + ct + "' --labels '" + vert + "' --label 99 -o bad.inp",
        dir.path().string());
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("label 99"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad.inp")));
}

TEST(LabelMaps, BoneAndLoadingDisksAreBondedAndValid)
{
    VDBMESH_REQUIRE_SHARED(im, "spinefe-verse004-l2/sub-verse004_0000_vertebra_21_im.nii.gz");
    VDBMESH_REQUIRE_SHARED(seg, "spinefe-verse004-l2/sub-verse004_0000_vertebra_21_seg.nii.gz");
    TempDir dir;
    for (const char* mode : {"hex-tet", "hex-pyramid-tet", "tet"}) {
        const auto r = runCommand(cliPath() + " mesh '" + im + "' --labels '" + seg +
                "' --label 1,2,3,4,5,6 --mode " + mode + " -o m.inp --report r.json -q",
            dir.path().string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const ParsedMesh m = readInp(dir.file("m.inp"));
        const InvariantReport check = checkMeshInvariants(m.mesh, std::string(mode) == "hex-tet");
        EXPECT_EQ(check.nonPositiveElements, 0u) << mode;
        EXPECT_TRUE(check.ok()) << mode << ": " << check.firstProblem;
        for (int l = 1; l <= 6; ++l)
            EXPECT_TRUE(m.elementSets.count("LABEL_" + std::to_string(l)))
                << mode << " label " << l;
        std::ifstream in(dir.file("r.json"));
        EXPECT_EQ(nlohmann::json::parse(in)["counts"]["components"].get<int>(), 1)
            << mode << ": disks bonded to the bone";
    }
}

// The bounding box of one label's voxels in LPS, from a .nii.gz's sform read with zlib.
std::array<std::array<double, 3>, 2>
labelBoxFromNifti(const std::string& path, int label)
{
    gzFile f = gzopen(path.c_str(), "rb");
    char header[352];
    gzread(f, header, 352);
    std::int16_t dim[8], datatype;
    float voxOffset, srow[3][4];
    std::memcpy(dim, header + 40, 16);
    std::memcpy(&datatype, header + 70, 2);
    std::memcpy(&voxOffset, header + 108, 4);
    std::memcpy(srow, header + 280, 48);
    EXPECT_EQ(datatype, 2) << "expected uint8 labels";
    gzseek(f, long(voxOffset), SEEK_SET);
    std::vector<unsigned char> v(std::size_t(dim[1]) * dim[2] * dim[3]);
    gzread(f, v.data(), unsigned(v.size()));
    gzclose(f);
    std::array<std::array<double, 3>, 2> box{{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}}};
    for (int k = 0; k < dim[3]; ++k)
        for (int j = 0; j < dim[2]; ++j)
            for (int i = 0; i < dim[1]; ++i) {
                if (v[std::size_t(i) + std::size_t(dim[1]) * (j + std::size_t(dim[2]) * k)] !=
                    label)
                    continue;
                for (int r = 0; r < 3; ++r) {
                    double x = srow[r][0] * i + srow[r][1] * j + srow[r][2] * k + srow[r][3];
                    if (r < 2) x = -x;  // RAS -> LPS
                    box[0][r] = std::min(box[0][r], x);
                    box[1][r] = std::max(box[1][r], x);
                }
            }
    return box;
}

TEST(LabelMaps, DicomLabelLandsOnTheLabelMapsCoordinates)
{
    VDBMESH_REQUIRE_SHARED(dicom, "totalseg-ct-dicom/dicom");
    VDBMESH_REQUIRE_SHARED(seg, "totalseg-ct-dicom/example_seg_dicom.nii.gz");
    TempDir dir;
    const auto r = runCommand(cliPath() + " mesh '" + dicom + "' --labels '" + seg +
            "' --label 32 --largest -o t12.inp -q",
        dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& n : readInp(dir.file("t12.inp")).mesh.nodes) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], n[a]);
            hi[a] = std::max(hi[a], n[a]);
        }
    }
    const auto box = labelBoxFromNifti(seg, 32);
    const double tolerance[3] = {0.98, 0.98, 2.0};  // one voxel
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(lo[a], box[0][a], tolerance[a]) << "axis " << a;
        EXPECT_NEAR(hi[a], box[1][a], tolerance[a]) << "axis " << a;
    }
}

}  // namespace
}  // namespace vdbmesh::test
