/// @file load_case_result.h
/// @brief What a solved vdbmesh deck carries: the reaction force along the axis and the
/// torque about it on the loaded end, and the stiffness they give.
#pragma once

#include "vdbmesh/readback/ccx_results.h"
#include "vdbmesh/readback/inp_deck.h"

namespace vdbmesh {

struct LoadCaseResult
{
    std::string loadCase;  ///< "compression" or "torsion"
    double applied = 0;    ///< the deck's displacement (mm) or angle (rad)
    double force = 0;      ///< N, reaction on the loaded end along the axis
    double torque = 0;     ///< N mm, reaction moment on the loaded end about the axis
    /// N/mm (compression: -force / displacement) or N mm/rad (torsion: torque / angle).
    double stiffness = 0;
    std::size_t nodes = 0;  ///< nodes whose reactions were summed
};

/// @brief Sums the reactions of the deck's reaction set (and moment set, for CalculiX's rigid
/// bodies) about the deck's axis through its centre.
/// @throw InputError if the deck has no vdbmesh load, its load is 0, the printout lacks the set,
/// or the reactions about the load's own axis sum to zero.
LoadCaseResult loadCaseResult(const InpDeck& deck, const CcxDat& dat, const std::string& datPath);

}  // namespace vdbmesh
