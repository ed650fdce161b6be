// The FE model part of an .inp: only keywords documented in both the ABAQUS and the CalculiX
// manuals (README lists them). Where the dialects differ (rigid bodies) both forms are here.
#include "vdbmesh/util/vec3.h"
#include "write/inp_model_writer.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vdbmesh::detail {

namespace {

void
putFaces(TextOutput& out, const char* name, const std::vector<ElementFace>& faces)
{
    if (faces.empty()) return;
    out.put(std::string("*SURFACE, NAME=") + name + ", TYPE=ELEMENT\n");
    for (const auto& f : faces) {
        out.putUnsigned(std::uint64_t(f.element) + 1);
        out.put(", S", 3);
        out.putUnsigned(f.face);
        out.put('\n');
    }
}

void
putVector(TextOutput& out, const Vec3& v)
{
    for (int a = 0; a < 3; ++a) {
        if (a) out.put(',');
        out.putDouble(v[a]);
    }
}

void
putNode(TextOutput& out, std::uint64_t id, const Vec3& p)
{
    out.putUnsigned(id);
    for (double v : p) {
        out.put(", ", 2);
        out.putDouble(v);
    }
    out.put('\n');
}

// One *BOUNDARY data line: node or set, dof, value.
void
putFixed(TextOutput& out, const std::string& where, int dof, double value)
{
    out.put(where + ", " + std::to_string(dof) + ", " + std::to_string(dof) + ", ");
    out.putDouble(value);
    out.put('\n');
}

void
putTransform(TextOutput& out, const std::string& set, const LoadFrame& frame)
{
    if (!frame.transformed) return;
    out.put("*TRANSFORM, NSET=" + set + ", TYPE=R\n");
    putVector(out, frame.e1);
    out.put(',');
    putVector(out, frame.e2);
    out.put('\n');
}

// What fe-run reads back: the load, the set whose reactions carry it, the axis and centre.
void
putLoadComment(
    TextOutput& out, const FeModel& model, const std::string& set, const std::string& momentSet)
{
    const bool torsion = model.loadCase == LoadCase::TORSION;
    out.put(std::string("** vdbmesh load: case=") + (torsion ? "torsion" : "compression") +
        " set=" + set);
    if (!momentSet.empty()) out.put(" moment-set=" + momentSet);
    out.put(" axis=");
    putVector(out, model.axis);
    out.put(" centre=");
    putVector(out, model.rotationCentre);
    out.put(torsion ? " angle=" : " displacement=");
    out.putDouble(torsion ? model.angle : model.displacement);
    out.put('\n');
}

std::string
staticLine(const FeModel& model)
{
    switch (model.solver) {
        case CcxSolver::ITERATIVE_CHOLESKY:
            return "*STATIC, SOLVER=ITERATIVE CHOLESKY\n";
        case CcxSolver::ITERATIVE_SCALING:
            return "*STATIC, SOLVER=ITERATIVE SCALING\n";
        case CcxSolver::DIRECT:
            break;
    }
    return "*STATIC\n";
}

void
putOutputRequests(TextOutput& out, const FeModel& model, const std::string& set,
    const std::string& momentSet = "")
{
    const std::string global = model.frame.transformed ? ", GLOBAL=YES" : "";
    out.put("*NODE PRINT, NSET=" + set + ", TOTALS=YES" + global + "\nRF\n");
    if (!momentSet.empty()) out.put("*NODE PRINT, NSET=" + momentSet + global + "\nRF\n");
    if (model.loadCase == LoadCase::TORSION) out.put("*EL PRINT, ELSET=SURFACE_ELEMENTS\nS\n");
    out.put("*NODE FILE\nU, RF\n*EL FILE\nS\n*END STEP\n");
}

// Rigid plates. ABAQUS: TIE NSET and the reference node's dofs 4-6 for rotation; CalculiX:
// NSET and an explicit ROT NODE whose dofs 1-3 are the rotations. The inferior plate is fixed;
// the superior one moves rigidly: translated along the axis or rotated about it.
void
writePlates(TextOutput& out, const FeModel& model, std::uint64_t nodeCount, InpDialect dialect)
{
    const bool ccx = dialect == InpDialect::CALCULIX;
    const std::string refInf = std::to_string(nodeCount + 1),
                      refSup = std::to_string(nodeCount + 2);
    const std::string rotInf = std::to_string(nodeCount + 3),
                      rotSup = std::to_string(nodeCount + 4);
    out.put("** Rigid end plates: reference nodes at the end sets' centroids.\n*NODE, "
            "NSET=REF_INFERIOR\n");
    putNode(out, nodeCount + 1, model.inferiorCentroid);
    out.put("*NODE, NSET=REF_SUPERIOR\n");
    putNode(out, nodeCount + 2, model.superiorCentroid);
    if (ccx) {
        out.put("*NODE, NSET=ROT_INFERIOR\n");
        putNode(out, nodeCount + 3, model.inferiorCentroid);
        out.put("*NODE, NSET=ROT_SUPERIOR\n");
        putNode(out, nodeCount + 4, model.superiorCentroid);
    }
    const std::string tie = ccx ? "NSET=" : "TIE NSET=";
    out.put("*RIGID BODY, " + tie + "INFERIOR, REF NODE=" + refInf +
        (ccx ? ", ROT NODE=" + rotInf : std::string()) + "\n");
    out.put("*RIGID BODY, " + tie + "SUPERIOR, REF NODE=" + refSup +
        (ccx ? ", ROT NODE=" + rotSup : std::string()) + "\n");
    // Rotational dof d of a reference node, in the dialect's numbering.
    auto rotation = [&](const std::string& ref, const std::string& rot, int d) {
        return ccx ? std::pair{rot, d} : std::pair{ref, d + 3};
    };
    const bool torsion = model.loadCase == LoadCase::TORSION;
    // Global dofs only: the plate's motion is the vector -displacement * axis (or the rotation
    // vector angle * axis), so no *TRANSFORM is needed, and CalculiX reports no reaction on a
    // transformed reference node.
    out.put("*BOUNDARY\n");
    for (int d = 1; d <= 3; ++d) {
        putFixed(out, refInf, d, 0.0);
        const auto [node, dof] = rotation(refInf, rotInf, d);
        putFixed(out, node, dof, 0.0);
    }
    for (int d = 1; d <= 3; ++d) {
        if (torsion) {
            putFixed(out, refSup, d, 0.0);
        } else {
            const auto [node, dof] = rotation(refSup, rotSup, d);
            putFixed(out, node, dof, 0.0);
        }
    }
    out.put("*STEP\n" + staticLine(model) + "*BOUNDARY\n");
    for (int d = 1; d <= 3; ++d) {
        if (torsion) {
            const auto [node, dof] = rotation(refSup, rotSup, d);
            putFixed(out, node, dof, model.angle * model.axis[d - 1]);
        } else {
            putFixed(out, refSup, d, -model.displacement * model.axis[d - 1]);
        }
    }
    putOutputRequests(out, model, "REF_SUPERIOR", ccx ? "ROT_SUPERIOR" : "");
}

// Compression on the end nodes themselves: INFERIOR fixed along the axis plus the pins.
void
writeNodeCompression(TextOutput& out, const FeModel& model)
{
    out.put("** Compression: INFERIOR fixed along the axis, pins against rigid-body motion,\n"
            "** SUPERIOR displaced towards INFERIOR.\n");
    putTransform(out, "INFERIOR", model.frame);
    putTransform(out, "SUPERIOR", model.frame);
    const int axial = model.frame.axialDof;
    out.put("*BOUNDARY\n");
    putFixed(out, "INFERIOR", axial, 0.0);
    for (const auto& [node, pinned] : model.rigidBodyPins)
        putFixed(out, std::to_string(node + 1), pinned, 0.0);
    out.put("*STEP\n" + staticLine(model) + "*BOUNDARY\n");
    putFixed(out, "SUPERIOR", axial, -model.frame.axialSign * model.displacement);
    putOutputRequests(out, model, "SUPERIOR");
}

// Torsion on the end nodes: INFERIOR clamped, each SUPERIOR node given angle * axis x r.
void
writeNodeTorsion(TextOutput& out, const VolumeMesh& mesh, const FeModel& model)
{
    out.put("** Torsion: INFERIOR clamped, SUPERIOR rotated rigidly about the axis (linearised).\n"
            "*BOUNDARY\nINFERIOR, 1, 3, 0.\n*STEP\n" +
        staticLine(model) + "*BOUNDARY\n");
    const Vec3& a = model.axis;
    for (auto v : model.superiorNodes) {
        const Vec3 r{mesh.nodes[3 * v] - model.rotationCentre[0],
            mesh.nodes[3 * v + 1] - model.rotationCentre[1],
            mesh.nodes[3 * v + 2] - model.rotationCentre[2]};
        const Vec3 u{model.angle * (a[1] * r[2] - a[2] * r[1]),
            model.angle * (a[2] * r[0] - a[0] * r[2]), model.angle * (a[0] * r[1] - a[1] * r[0])};
        for (int d = 0; d < 3; ++d) putFixed(out, std::to_string(v + 1), d + 1, u[d]);
    }
    putOutputRequests(out, model, "SUPERIOR");
}

}  // namespace

void
writeFeSets(TextOutput& out, const FeModel& model)
{
    if (!model.inferiorNodes.empty()) {
        out.put("*NSET, NSET=INFERIOR\n");
        putIdList(out, model.inferiorNodes, [](std::uint32_t v) { return v; });
    }
    if (!model.superiorNodes.empty()) {
        out.put("*NSET, NSET=SUPERIOR\n");
        putIdList(out, model.superiorNodes, [](std::uint32_t v) { return v; });
    }
    putFaces(out, "BOUNDARY", model.boundaryFaces);
    putFaces(out, "INFERIOR_FACES", model.inferiorFaces);
    putFaces(out, "SUPERIOR_FACES", model.superiorFaces);
    if (!model.boundaryFaces.empty()) {
        // Elements with a face on the boundary: where surface stresses are read.
        std::vector<std::uint32_t> surface;
        for (const auto& f : model.boundaryFaces) surface.push_back(f.element);
        surface.erase(std::unique(surface.begin(), surface.end()),
            surface.end());  // faces are sorted by element
        out.put("*ELSET, ELSET=SURFACE_ELEMENTS\n");
        putIdList(out, surface, [](std::uint32_t v) { return v; });
    }
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
        std::vector<std::uint32_t> members;
        for (std::size_t e = 0; e < model.elementMaterial.size(); ++e) {
            if (model.elementMaterial[e] == m) members.push_back(std::uint32_t(e));
        }
        if (members.empty()) continue;
        const auto& mat = model.materials[m];
        out.put("*ELSET, ELSET=" + mat.name + "_ELEMENTS\n");
        putIdList(out, members, [](std::uint32_t v) { return v; });
        out.put("*MATERIAL, NAME=" + mat.name + "\n*ELASTIC\n");
        out.putDouble(mat.youngsModulus);
        out.put(", ", 2);
        out.putDouble(mat.poissonRatio);
        out.put("\n*SOLID SECTION, ELSET=" + mat.name + "_ELEMENTS, MATERIAL=" + mat.name + "\n");
    }
}

void
writeFeModel(TextOutput& out, const VolumeMesh& mesh, const FeModel& model, InpDialect dialect)
{
    writeFeSets(out, model);
    if (model.loadCase == LoadCase::NONE) return;
    const bool ccx = dialect == InpDialect::CALCULIX;
    if (model.plates) {
        putLoadComment(out, model, "REF_SUPERIOR", ccx ? "ROT_SUPERIOR" : "");
        writePlates(out, model, mesh.nodeCount(), dialect);
    } else {
        putLoadComment(out, model, "SUPERIOR", "");
        if (model.loadCase == LoadCase::COMPRESSION) {
            writeNodeCompression(out, model);
        } else {
            writeNodeTorsion(out, mesh, model);
        }
    }
}

}  // namespace vdbmesh::detail
