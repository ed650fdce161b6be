// The paper's load cases on a model whose end sets are computed (fe_sets.cpp): which dofs are
// held, which are moved, and the frame they are written in.
#include "vdbmesh/fe/load_case.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/exact_sum.h"

#include "vdbmesh/util/vec3.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vdbmesh {

namespace {

Vec3
nodeAt(const VolumeMesh& mesh, std::uint32_t v)
{
    return {mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]};
}

// Exact sums (exact_sum.h): the centroid does not depend on the order of the node ids.
Vec3
centroidOf(const VolumeMesh& mesh, const std::vector<std::uint32_t>& nodes)
{
    std::array<ExactSum, 3> sum;
    for (auto v : nodes)
        for (int a = 0; a < 3; ++a) sum[std::size_t(a)].add(mesh.nodes[3 * std::size_t(v) + a]);
    Vec3 c{0, 0, 0};
    for (int a = 0; a < 3; ++a) c[a] = sum[std::size_t(a)].value() / double(nodes.size());
    return c;
}

using detail::cross;
using detail::dot;

// The part of p - q perpendicular to the axis.
Vec3
lateral(const Vec3& p, const Vec3& q, const Vec3& axis)
{
    Vec3 d{p[0] - q[0], p[1] - q[1], p[2] - q[2]};
    const double h = dot(d, axis);
    for (int a = 0; a < 3; ++a) d[a] -= h * axis[a];
    return d;
}

// Pins against rigid-body motion (compression without plates) and, along a rotated axis, the
// frame whose local x runs from pin A to pin B, so that B is held in local y alone.
void
choosePinsAndFrame(const VolumeMesh& mesh, FeModel& model)
{
    const Vec3 c = centroidOf(mesh, model.inferiorNodes);
    auto dist2 = [&](std::uint32_t v, const Vec3& p) {
        const Vec3 d = lateral(nodeAt(mesh, v), p, model.axis);
        return dot(d, d);
    };
    std::uint32_t nodeA = model.inferiorNodes.front(), nodeB = nodeA;
    for (auto v : model.inferiorNodes)
        if (dist2(v, c) < dist2(nodeA, c)) nodeA = v;
    const Vec3 pa = nodeAt(mesh, nodeA);
    for (auto v : model.inferiorNodes)
        if (dist2(v, pa) > dist2(nodeB, pa)) nodeB = v;
    const Vec3 ab = lateral(nodeAt(mesh, nodeB), pa, model.axis);
    LoadFrame& f = model.frame;
    if (f.transformed) {
        const double len = std::sqrt(dot(ab, ab));
        if (!(len > 0))
            throw ParameterError("fe.loadCase", "",
                "{fe.loadCase}: the inferior node set is a single point across the axis");
        for (int a = 0; a < 3; ++a) f.e1[a] = ab[a] / len;
        f.e2 = cross(model.axis, f.e1);
        model.rigidBodyPins = {{nodeA, 1}, {nodeA, 2}, {nodeB, 2}};
    } else {
        const int lat0 = f.lateralDofs[0] - 1, lat1 = f.lateralDofs[1] - 1;
        model.rigidBodyPins = {{nodeA, lat0 + 1}, {nodeA, lat1 + 1},
            {nodeB, (std::abs(ab[lat0]) >= std::abs(ab[lat1]) ? lat1 : lat0) + 1}};
    }
}

}  // namespace

void
setLoadCase(const VolumeMesh& mesh, const LoadParams& params, FeModel& model)
{
    if (std::abs(dot(model.axis, model.axis) - 1.0) > 1e-9)
        throw ParameterError("fe.axis", "", "{fe.axis}: the model's axis is not a unit vector");
    if (model.inferiorNodes.empty() || model.superiorNodes.empty())
        throw ParameterError("fe.loadCase", "", "{fe.loadCase}: an end node set is empty");
    std::vector<std::uint32_t> both;
    std::set_intersection(model.inferiorNodes.begin(), model.inferiorNodes.end(),
        model.superiorNodes.begin(), model.superiorNodes.end(), std::back_inserter(both));
    if (!both.empty()) {
        throw ParameterError("fe.bandMm", "",
            "{fe.loadCase}: " + std::to_string(both.size()) +
                " nodes are in both end sets (the body is shorter than two {fe.bandMm} widths)");
    }
    model.loadCase = params.loadCase;
    model.displacement = params.displacement;
    model.angle = params.angle;
    model.plates = params.plates;
    // Only compression on the end nodes needs a local frame (one dof along the axis held, the
    // lateral ones free); torsion and the plates prescribe whole global vectors.
    model.frame = LoadFrame{};
    model.frame.transformed = params.loadCase == LoadCase::COMPRESSION && !params.plates;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(std::abs(model.axis[a]) - 1.0) < 1e-12) {
            model.frame = LoadFrame{};
            model.frame.axialDof = a + 1;
            model.frame.axialSign = model.axis[a] > 0 ? 1.0 : -1.0;
            model.frame.lateralDofs = {(a + 1) % 3 + 1, (a + 2) % 3 + 1};
        }
    }
    model.inferiorCentroid = centroidOf(mesh, model.inferiorNodes);
    model.superiorCentroid = centroidOf(mesh, model.superiorNodes);
    model.rotationCentre = model.superiorCentroid;
    model.rigidBodyPins.clear();
    if (params.loadCase == LoadCase::COMPRESSION && !params.plates) choosePinsAndFrame(mesh, model);
}

namespace {
constexpr const char* kLoadCaseNames[] = {"none", "compression", "torsion"};
constexpr const char* kSolverNames[] = {"direct", "iterative", "iterative-scaling"};
}  // namespace

const char*
loadCaseName(LoadCase loadCase)
{
    return kLoadCaseNames[int(loadCase)];
}

LoadCase
parseLoadCase(const std::string& name)
{
    for (int c = 0; c < 3; ++c) {
        if (name == kLoadCaseNames[c]) return LoadCase(c);
    }
    throw UsageError("unknown load case '" + name + "' (expected none, compression or torsion)");
}

const char*
ccxSolverName(CcxSolver solver)
{
    return kSolverNames[int(solver)];
}

CcxSolver
parseCcxSolver(const std::string& name)
{
    for (int s = 0; s < 3; ++s) {
        if (name == kSolverNames[s]) return CcxSolver(s);
    }
    throw UsageError(
        "unknown solver '" + name + "' (expected direct, iterative or iterative-scaling)");
}

}  // namespace vdbmesh
