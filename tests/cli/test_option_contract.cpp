// The option contract of `vdbmesh mesh` (parameter_rules.h): every option its --help lists
// either changes the mesh (the file without its heading) on a fixture chosen for it, or is
// refused with exit 2 naming what it needs or conflicts with, or never changes a byte. The
// options are read from the parser's own help, so a new option without a case here, or
// without a rule in the library, fails the walk.
#include "support/mesh_files.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_dir.h"

#include "option_names.h"

#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/read/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace vdbmesh::test {
namespace {

// How one option is tried: `base` both runs share (what the option needs to act), the run with
// `value` compared with the run with `other` (absent: the option left out).
struct OptionCase
{
    std::string value, base, other;
    std::string input = "scan.nii";
    std::string output = "mesh.inp";
};

OptionCase
tried(std::string value, std::string base = "", std::string other = "",
    std::string input = "scan.nii", std::string output = "mesh.inp")
{
    return {
        std::move(value), std::move(base), std::move(other), std::move(input), std::move(output)};
}

// The options of the command line's own, which set no parameter: what they do to the mesh
// file is checked like a neutral parameter's (nothing), or elsewhere (input, output, rerun).
const std::set<std::string> kStructural{"--help", "--output", "--from-report"};

// The fixture (writeFixtures): a graded solid with a cavity and a loose 27-voxel island, a
// faint rim (hysteresis), a label map splitting the solid in two, and names for the labels.
const char* const kDeck = "--largest --material 10000,0.3";

const std::map<std::string, OptionCase>&
optionCases()
{
    static const std::map<std::string, OptionCase> cases{
        {"--series", tried("2", "", "", "dicom")},
        {"--resample", tried("", "", "", "dicom-gap")},
        {"--iso", tried("500")},
        {"--largest", tried("")},
        {"--seed", tried("10,10,10")},
        {"--min-volume", tried("5")},
        {"--island-voxels", tried("40")},
        {"--island-fraction", tried("0.05")},
        {"--fill-cavities", tried("")},
        {"--roi", tried("0,0,0,15,23,23")},
        {"--roi-mm", tried("0,0,0,7,11.5,11.5")},
        {"--voxel-size", tried("0.6")},
        {"--smooth", tried("0.6")},
        {"--hysteresis", tried("100")},
        {"--close", tried("1")},
        {"--open", tried("1")},
        {"--labels", tried("labels.nii")},
        {"--label", tried("1", "--labels labels.nii")},
        {"--label-names", tried("names.txt", "--labels labels.nii")},
        {"--no-streaming", tried("")},
        {"--sdf", tried("0.5")},
        {"--warp", tried("0.3")},
        {"--relax", tried("0")},
        {"--relax-shift", tried("0")},
        {"--mode", tried("tet")},
        {"--order", tried("2")},
        {"--dialect", tried("calculix", "--mode hex-pyramid-tet")},
        {"--threads", tried("1")},
        {"--slabs", tried("3")},
        {"--report", tried("report.json")},
        {"--max-memory", tried("64G")},
        {"--ras", tried("")},
        {"--allow-empty", tried("")},
        {"--compress", tried("", "", "", "scan.nii", "mesh.vtu")},
        {"--grids", tried("grids.vdb")},
        {"--no-quality", tried("")},
        {"--profile", tried("")},
        {"--quiet", tried("")},
        {"--axis", tried("1,0,0")},
        {"--band", tried("2")},
        {"--material", tried("10000,0.3")},
        {"--bone-materials", tried("")},
        {"--density", tried("-0.2,0.002", "--bone-materials")},
        {"--modulus", tried("3000,2", "--bone-materials")},
        {"--bins", tried("4", "--bone-materials")},
        {"--min-modulus", tried("5", "--bone-materials --density -0.5,0.001")},
        {"--bone-poisson", tried("0.25", "--bone-materials")},
        {"--label-material", tried("1=5000,0.3", "--labels labels.nii --material 10000,0.3")},
        {"--deck", tried("compression --displacement 0.1", kDeck)},
        {"--plates", tried("", std::string(kDeck) + " --deck compression --displacement 0.1")},
        {"--displacement", tried("0.2", std::string(kDeck) + " --deck compression", "0.1")},
        {"--solver",
            tried("iterative",
                std::string(kDeck) + " --deck compression --displacement 0.1 --dialect calculix")},
        {"--angle", tried("4", std::string(kDeck) + " --deck torsion", "2")},
    };
    return cases;
}

// 24^3 voxels of 0.5 mm: a ball of radius 7 voxels graded 200..1200 HU with a cavity of
// radius 2, a rim of 150 HU one voxel thick around its upper half, a 3^3 island of 800 HU.
void
writeFixtures(const TempDir& dir)
{
    DenseImage scan;
    scan.dims = {24, 24, 24};
    scan.geometry.spacing = {0.5, 0.5, 0.5};
    scan.values.assign(scan.voxelCount(), -1000.0f);
    DenseImage labels = scan;
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 24; ++j)
            for (int i = 0; i < 24; ++i) {
                const std::size_t v = std::size_t(i) + 24 * (std::size_t(j) + 24 * std::size_t(k));
                const double r =
                    std::sqrt(double((i - 9) * (i - 9) + (j - 9) * (j - 9) + (k - 9) * (k - 9)));
                float& value = scan.values[v];
                if (r <= 7 && r > 2) {
                    value = float(200 + 1000 * (7 - r) / 5);
                    labels.values[v] = i < 9 ? 1.0f : 2.0f;
                } else if (r > 7 && r <= 8 && k > 9) {
                    value = 150;
                } else {
                    labels.values[v] = 0;
                }
                if (i >= 19 && i <= 21 && j >= 19 && j <= 21 && k >= 19 && k <= 21) value = 800;
            }
    for (auto& l : labels.values) l = l < 0 ? 0.0f : l;
    writeImage(dir.file("scan.nii"), scan);
    writeImage(dir.file("labels.nii"), labels);
    std::ofstream(dir.file("names.txt")) << "1 LEFT\n2 RIGHT\n";
}

// The options `vdbmesh mesh --help` lists, by their long names.
std::set<std::string>
helpOptions(const TempDir& dir)
{
    const CommandResult r = runCommand(cliPath() + " mesh --help", dir.path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::set<std::string> options;
    const std::regex name(R"(^\s+(?:-[a-z],)?(--[a-z][a-z0-9-]*))");
    std::istringstream lines(r.out);
    std::string line;
    std::smatch m;
    while (std::getline(lines, line)) {
        if (std::regex_search(line, m, name)) options.insert(m[1]);
    }
    return options;
}

// The mesh file without its heading: the record of what made it, not the mesh.
std::string
meshBody(const std::string& path)
{
    std::string bytes = readBytes(path);
    if (bytes.rfind("*HEADING\n", 0) == 0) {
        std::size_t end = bytes.find("\n*", 9);
        return end == std::string::npos ? bytes : bytes.substr(end);
    }
    const std::size_t open = bytes.find("<!--"), close = bytes.find("-->");
    if (open != std::string::npos && close != std::string::npos)
        bytes.erase(open, close + 3 - open);
    return bytes;
}

class Runner
{
public:
    explicit Runner(const TempDir& dir) : mDir(dir) {}

    // Runs `mesh INPUT ARGS -o OUTPUT` and returns its exit code; `bytes` gets the file.
    int run(const std::string& input, const std::string& args, const std::string& output,
        std::string* bytes = nullptr, bool body = false, std::string* err = nullptr)
    {
        const std::string out = "run" + std::to_string(mRuns++) + "-" + output;
        const CommandResult r =
            runCommand(cliPath() + " mesh " + input + " -q " + args + " -o " + out + " 2>&1",
                mDir.path().string());
        if (err) *err = r.out + r.err;
        if (r.exitCode == 0 && bytes)
            *bytes = body ? meshBody(mDir.file(out)) : readBytes(mDir.file(out));
        return r.exitCode;
    }

private:
    const TempDir& mDir;
    int mRuns = 0;
};

std::string
inputPath(const std::string& fixture, const TempDir& dir)
{
    if (fixture == "dicom") return sharedData("totalseg-ct-dicom/dicom");
    if (fixture == "dicom-gap") return dir.file("gap");
    return fixture;
}

// A copy of the shared series without its 10th file: a gap, which only --resample reads.
void
writeGapSeries(const TempDir& dir, const std::string& series)
{
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(series)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::filesystem::create_directory(dir.file("gap"));
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (i != 9) std::filesystem::copy_file(files[i], dir.path() / "gap" / files[i].filename());
    }
}

// Whether `err` names one of the options of `args` (the option tried or one its case needs:
// the first one the table refuses is named).
bool
namesOneOf(const std::string& err, const std::string& args)
{
    std::istringstream words(args);
    std::string word;
    while (words >> word) {
        if (word.rfind("--", 0) == 0 && err.find(word) != std::string::npos) return true;
    }
    return false;
}

std::string
optionText(const std::string& option, const std::string& value)
{
    return value.empty() ? option : option + " " + value;
}

TEST(OptionContract, EveryMeshOptionActsIsRefusedOrIsNeutral)
{
    TempDir dir;
    writeFixtures(dir);
    const std::string dicom = sharedData("totalseg-ct-dicom/dicom");
    if (!dicom.empty()) writeGapSeries(dir, dicom);
    Runner runner(dir);
    const std::set<std::string> options = helpOptions(dir);
    ASSERT_GE(options.size(), 50u) << "the help lists too few options";
    const std::string dicomCrop = " --roi 200,200,0,263,263,19 --allow-empty";
    // A grid file, for the options that need a scan image.
    ASSERT_EQ(runner.run("scan.nii", "--grids grids.vdb", "mesh.inp"), 0);

    for (const std::string& option : options) {
        SCOPED_TRACE(option);
        if (kStructural.count(option)) continue;
        const auto found = optionCases().find(option);
        ASSERT_NE(found, optionCases().end()) << option << " has no case in this walk";
        const OptionCase& c = found->second;
        const std::vector<std::string> paths = cli::parametersOfOption(option);
        bool changesMesh = false;
        for (const auto& path : paths) {
            const ParameterRule* rule = parameterRule(path);
            ASSERT_NE(rule, nullptr) << path << " has no rule (parameter_rules.cpp)";
            changesMesh = changesMesh || rule->effect == ParameterEffect::MESH;
        }
        if (c.input.rfind("dicom", 0) == 0 && dicom.empty()) {
            std::cout << "[ skipped  ] " << option << ": the shared DICOM series is absent\n";
            continue;
        }
        const std::string input = inputPath(c.input, dir);
        const std::string base = c.base + (c.input.rfind("dicom", 0) == 0 ? dicomCrop : "");
        std::string with, without, err;
        const int withCode = runner.run(input, base + " " + optionText(option, c.value), c.output,
            &with, !paths.empty() && changesMesh, &err);
        const int withoutCode =
            runner.run(input, base + (c.other.empty() ? "" : " " + optionText(option, c.other)),
                c.output, &without, !paths.empty() && changesMesh);
        if (option == "--series") {
            // The shared folder holds one series: asking for a second is refused (exit 3).
            EXPECT_EQ(withCode, 3) << err;
            EXPECT_EQ(withoutCode, 0);
            continue;
        }
        if (option == "--resample") {
            EXPECT_EQ(withCode, 0) << err;
            EXPECT_EQ(withoutCode, 3) << "the series with a gap was read without --resample";
            continue;
        }
        ASSERT_EQ(withCode, 0) << err;
        ASSERT_EQ(withoutCode, 0);
        if (!changesMesh) {
            EXPECT_TRUE(with == without) << option << " is neutral but changed the mesh file";
            continue;
        }
        EXPECT_FALSE(with == without) << option << " changed nothing but the heading";

        // What it needs and what it excludes, each refused with exit 2 naming the other.
        std::set<std::string> needed;
        for (const auto& path : paths) {
            const ParameterRule& rule = *parameterRule(path);
            for (const auto& relation : rule.relations) {
                const std::string first = cli::optionName(relation.others[0]).value();
                if (relation.kind == ParameterRelation::NEEDS) {
                    for (const auto other : relation.others)
                        needed.insert(cli::optionName(other).value());
                    continue;
                }
                const auto otherCase = optionCases().find(first);
                ASSERT_NE(otherCase, optionCases().end()) << first;
                std::string otherValue = otherCase->second.value;
                if (!relation.value.empty()) {
                    const auto v = nlohmann::json::parse(relation.value);
                    otherValue = v.is_string() ? v.get<std::string>() : v.dump();
                }
                const int code = runner.run(input,
                    base + " " + optionText(option, c.value) + " " + optionText(first, otherValue),
                    c.output, nullptr, false, &err);
                EXPECT_EQ(code, 2) << option << " with " << first << " was accepted";
                EXPECT_NE(err.find(first), std::string::npos) << err;
            }
            if (!rule.outputs.empty()) {
                const int code = runner.run(input, base + " " + optionText(option, c.value),
                    "surface.stl", nullptr, false, &err);
                EXPECT_EQ(code, 2) << option << " was accepted for .stl";
                EXPECT_TRUE(namesOneOf(err, option + " " + base)) << err;
            }
            if (rule.input == InputKind::IMAGE) {
                const int code = runner.run("grids.vdb", base + " " + optionText(option, c.value),
                    c.output, nullptr, false, &err);
                EXPECT_EQ(code, 2) << option << " was accepted for a .vdb grid";
                EXPECT_TRUE(namesOneOf(err, option + " " + base)) << err;
            }
        }
        if (!needed.empty() && !c.base.empty()) {
            // Without what it needs (the case's base), it is refused naming one of them.
            const int code =
                runner.run(input, optionText(option, c.value), c.output, nullptr, false, &err);
            EXPECT_EQ(code, 2) << option << " was accepted without " << c.base;
            bool named = false;
            for (const auto& n : needed) named = named || err.find(n) != std::string::npos;
            EXPECT_TRUE(named) << err;
        }
    }
}

}  // namespace
}  // namespace vdbmesh::test
