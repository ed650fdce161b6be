#include "vdbmesh/readback/load_case_result.h"

#include "vdbmesh/util/errors.h"

namespace vdbmesh {

LoadCaseResult
loadCaseResult(const InpDeck& deck, const CcxDat& dat, const std::string& datPath)
{
    const InpLoad& load = deck.load;
    if (load.loadCase.empty())
        throw InputError(datPath +
            ": its deck has no \"** vdbmesh load:\" line (write it with mesh {fe.loadCase})");
    if (load.value == 0) {
        throw InputError(datPath + ": its deck's " +
            (load.loadCase == "torsion" ? "angle" : "displacement") +
            " is 0, which carries no load");
    }
    LoadCaseResult r;
    r.loadCase = load.loadCase;
    r.applied = load.value;
    const auto& a = load.axis;
    auto forcesOf = [&](const std::string& set) -> const CcxNodeVectors& {
        const auto at = dat.forces.find(set);
        if (at == dat.forces.end() || at->second.nodes.empty()) {
            throw InputError(datPath + ": no reaction forces printed for set " + set +
                " (did the analysis finish?)");
        }
        return at->second;
    };
    const CcxNodeVectors& f = forcesOf(load.reactionSet);
    for (std::size_t i = 0; i < f.nodes.size(); ++i) {
        const double* rf = &f.values[3 * i];
        r.force += rf[0] * a[0] + rf[1] * a[1] + rf[2] * a[2];
        const auto at = deck.nodeIndex.find(f.nodes[i]);
        if (at == deck.nodeIndex.end())
            throw InputError(
                datPath + ": node " + std::to_string(f.nodes[i]) + " is not in the deck");
        const double* p = &deck.nodes[3 * std::size_t(at->second)];
        const double d[3] = {p[0] - load.centre[0], p[1] - load.centre[1], p[2] - load.centre[2]};
        const double m[3] = {
            d[1] * rf[2] - d[2] * rf[1], d[2] * rf[0] - d[0] * rf[2], d[0] * rf[1] - d[1] * rf[0]};
        r.torque += m[0] * a[0] + m[1] * a[1] + m[2] * a[2];
    }
    r.nodes = f.nodes.size();
    if (!load.momentSet.empty()) {  // CalculiX's rotational node: its "forces" are moments
        const CcxNodeVectors& m = forcesOf(load.momentSet);
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            r.torque +=
                m.values[3 * i] * a[0] + m.values[3 * i + 1] * a[1] + m.values[3 * i + 2] * a[2];
    }
    // A solve whose loaded end carries nothing is a broken model (no stiffness of 0 reported).
    if ((r.loadCase == "torsion" ? r.torque : r.force) == 0) {
        throw InputError(datPath + ": the reactions on set " + load.reactionSet +
            " sum to zero; the solve carried no load");
    }
    r.stiffness = r.loadCase == "torsion" ? r.torque / r.applied : -r.force / r.applied;
    return r;
}

}  // namespace vdbmesh
