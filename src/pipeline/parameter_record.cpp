// PipelineParams as data, by path: one visitor names every field once, and writing, reading
// and the record all go through it, so a new field cannot be written but not read.
#include "vdbmesh/pipeline/parameter_record.h"

#include "vdbmesh/mesher/mesh_scan.h"
#include "vdbmesh/pipeline/parameter_rules.h"
#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/file_hash.h"
#include "vdbmesh/util/whole_file.h"

#include <cmath>
#include <fstream>
#include <limits>

namespace vdbmesh {

namespace {

// Calls visit(path, field) for every field of `p`, in the order of parameterRules().
template<typename Params, typename Visit>
void
visitParameters(Params& p, Visit&& visit)
{
    visit("threads", p.threads);
    visit("read.series", p.read.series);
    visit("read.resampleSlices", p.read.resampleSlices);
    visit("read.streaming", p.read.streaming);
    auto& prepare = p.prepare;
    visit("prepare.iso", prepare.iso);
    visit("prepare.roiIndex", prepare.roiIndex);
    visit("prepare.roiMm", prepare.roiMm);
    visit("prepare.voxelSizeMm", prepare.voxelSizeMm);
    visit("prepare.smoothSigmaMm", prepare.smoothSigmaMm);
    visit("prepare.labelsFile", prepare.labelsFile);
    visit("prepare.labels", prepare.labels);
    visit("prepare.labelNamesFile", prepare.labelNamesFile);
    visit("prepare.hysteresisLow", prepare.hysteresisLow);
    visit("prepare.keepLargest", prepare.keepLargest);
    visit("prepare.seeds", prepare.seeds);
    visit("prepare.minVolumeMm3", prepare.minVolumeMm3);
    visit("prepare.islandVoxels", prepare.islandVoxels);
    visit("prepare.islandFraction", prepare.islandFraction);
    visit("prepare.fillCavities", prepare.fillCavities);
    visit("prepare.closeVoxels", prepare.closeVoxels);
    visit("prepare.openVoxels", prepare.openVoxels);
    visit("mesh.sdf", p.mesh.sdf);
    visit("mesh.mode", p.mesh.mode);
    visit("mesh.order", p.mesh.order);
    visit("mesh.maxMemoryBytes", p.mesh.maxMemoryBytes);
    visit("mesh.allowEmpty", p.mesh.allowEmpty);
    visit("mesh.slabs", p.mesh.slabs);
    visit("improve.warpAlpha", p.improve.warpAlpha);
    visit("improve.relaxPasses", p.improve.relaxPasses);
    visit("improve.relaxShift", p.improve.relaxShift);
    auto& fe = p.fe;
    visit("fe.axis", fe.axis);
    visit("fe.bandMm", fe.bandMm);
    visit("fe.material", fe.material);
    visit("fe.boneMaterials", fe.boneMaterials);
    visit("fe.bone.densityIntercept", fe.bone.densityIntercept);
    visit("fe.bone.densitySlope", fe.bone.densitySlope);
    visit("fe.bone.modulusCoefficient", fe.bone.modulusCoefficient);
    visit("fe.bone.modulusExponent", fe.bone.modulusExponent);
    visit("fe.bone.minimumModulus", fe.bone.minimumModulus);
    visit("fe.bone.poissonRatio", fe.bone.poissonRatio);
    visit("fe.bone.bins", fe.bone.bins);
    visit("fe.bone.calibrationGiven", fe.bone.calibrationGiven);
    visit("fe.labelMaterials", fe.labelMaterials);
    visit("fe.loadCase", fe.loadCase);
    visit("fe.displacementMm", fe.displacementMm);
    visit("fe.angleDeg", fe.angleDeg);
    visit("fe.plates", fe.plates);
    visit("fe.solver", fe.solver);
    visit("quality.measure", p.quality.measure);
    visit("output.dialect", p.output.dialect);
    visit("output.ras", p.output.ras);
    visit("output.compress", p.output.compress);
    visit("output.gridsPath", p.output.gridsPath);
}

// Values to JSON: NaN and an absent optional as null, enums by name; the rest as nlohmann
// writes them (doubles in their shortest exact decimal).
template<typename T>
nlohmann::json
encode(const T& v)
{
    return nlohmann::json(v);
}
nlohmann::json
encode(double v)
{
    return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
}
nlohmann::json
encode(ElementMode v)
{
    return elementModeName(v);
}
nlohmann::json
encode(InpDialect v)
{
    return inpDialectName(v);
}
nlohmann::json
encode(LoadCase v)
{
    return loadCaseName(v);
}
nlohmann::json
encode(CcxSolver v)
{
    return ccxSolverName(v);
}
template<typename T>
nlohmann::json
encode(const std::optional<T>& v)
{
    return v ? encode(*v) : nlohmann::json();
}

template<typename T>
void
decode(const nlohmann::json& j, T& v)
{
    j.get_to(v);
}
void
decode(const nlohmann::json& j, double& v)
{
    v = j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}
void
decode(const nlohmann::json& j, ElementMode& v)
{
    v = parseElementMode(j.get<std::string>());
}
void
decode(const nlohmann::json& j, InpDialect& v)
{
    v = parseInpDialect(j.get<std::string>());
}
void
decode(const nlohmann::json& j, LoadCase& v)
{
    v = parseLoadCase(j.get<std::string>());
}
void
decode(const nlohmann::json& j, CcxSolver& v)
{
    v = parseCcxSolver(j.get<std::string>());
}
template<typename T>
void
decode(const nlohmann::json& j, std::optional<T>& v)
{
    if (j.is_null()) {
        v.reset();
        return;
    }
    T value{};
    decode(j, value);
    v = value;
}

}  // namespace

nlohmann::json
parameterValues(const PipelineParams& params)
{
    nlohmann::json out = nlohmann::json::object();
    visitParameters(params, [&](const char* path, const auto& v) { out[path] = encode(v); });
    return out;
}

void
setParameterValues(PipelineParams& params, const nlohmann::json& values)
{
    if (!values.is_object()) throw UsageError("parameters: expected an object of path: value");
    std::size_t known = 0;
    visitParameters(params, [&](const char* path, auto& v) {
        const auto it = values.find(path);
        if (it == values.end()) return;
        ++known;
        try {
            decode(*it, v);
        } catch (const nlohmann::json::exception&) {
            throw UsageError(std::string("parameter ") + path + ": " + it->dump() +
                " is not a value of its type");
        } catch (const UsageError& e) {
            throw UsageError(std::string("parameter ") + path + ": " + e.what());
        }
    });
    if (known == values.size()) return;
    const nlohmann::json all = parameterValues(PipelineParams{});
    for (const auto& [key, value] : values.items()) {
        if (!all.contains(key)) throw UsageError("unknown parameter '" + key + "'");
    }
}

nlohmann::json
meshParameterRecord(const PipelineParams& params)
{
    nlohmann::json record = nlohmann::json::object();
    const nlohmann::json values = parameterValues(params);
    for (const auto& rule : parameterRules()) {
        if (rule.effect == ParameterEffect::MESH) {
            const std::string path(rule.path);
            record[path] = values.at(path);
        }
    }
    // The passes as run, not "the default": a rerun must not follow a changed default.
    record["improve.relaxPasses"] = params.improve.passes(params.mesh.mode);
    return record;
}

std::vector<std::string>
recordLines(const nlohmann::json& record, std::size_t width)
{
    const std::string lead = "parameters:";
    std::vector<std::string> lines;
    std::string line = lead;
    for (const auto& [path, value] : record.items()) {
        const std::string item = " " + path + "=" + value.dump();
        if (line.size() > lead.size() && line.size() + item.size() > width) {
            lines.push_back(line);
            line = lead;
        }
        line += item;
    }
    lines.push_back(line);
    return lines;
}

std::string
jobDigest(const std::string& inputSha256, const nlohmann::json& record)
{
    return sha256Text(
        std::string("vdbmesh " VDBMESH_VERSION "\n") + inputSha256 + "\n" + record.dump() + "\n");
}

std::string
recordedJobDigest(const std::string& meshPath)
{
    // The heading is the file's first kilobytes (its longest part, a labels file's path, is
    // far shorter than this).
    std::ifstream in(meshPath, std::ios::binary);
    std::string head(64 * 1024, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    const std::string mark = "job: ";
    for (std::size_t at = head.find(mark); at != std::string::npos; at = head.find(mark, at + 1)) {
        const std::size_t begin = at + mark.size();
        if (begin + 64 > head.size()) break;
        const std::string digest = head.substr(begin, 64);
        const bool hex = digest.find_first_not_of("0123456789abcdef") == std::string::npos;
        const bool ends = begin + 64 == head.size() ||
            std::string("0123456789abcdef").find(head[begin + 64]) == std::string::npos;
        if (hex && ends) return digest;
    }
    return "";
}

RecordedJob
readRecordedJob(const std::string& reportPath)
{
    RecordedJob job;
    try {
        const nlohmann::json report = nlohmann::json::parse(readWholeFile(reportPath));
        if (!report.is_object() || report.value("tool", "") != "vdbmesh" ||
            !report.contains("parameters"))
            throw InputError(reportPath + ": not a vdbmesh mesh report (no \"parameters\")");
        setParameterValues(job.params, report.at("parameters"));
        job.input = report.at("input").at("path").get<std::string>();
        job.inputSha256 = report.at("input").at("sha256").get<std::string>();
        job.output = report.at("options").at("output").get<std::string>();
        job.version = report.at("version").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
        throw InputError(reportPath + ": not a vdbmesh mesh report (" + e.what() + ")");
    } catch (const UsageError& e) {
        throw InputError(reportPath + ": " + e.what());
    }
    return job;
}

void
checkRecordedInput(
    const RecordedJob& job, const std::string& inputPath, const std::string& reportPath)
{
    const std::string digest = sha256File(inputPath);
    if (digest != job.inputSha256)
        throw InputError(inputPath + ": not the input " + reportPath + " recorded (SHA-256 " +
            digest + ", recorded " + (job.inputSha256.empty() ? "none" : job.inputSha256) + ")");
}

}  // namespace vdbmesh
