// Mirror conditions of a scene: the mirror-image bonds their edges need, made before the DOF map.
// A symmetry line through disc centres is what a "symmetry" condition (normal displacement zero)
// assumes; a packing cut by the domain edge has its edge discs scattered within a radius of the
// line, and holding them all at zero normal displacement strains the edge band (uniform heating
// of a free body then gives edge stresses of hundreds of MPa). A mirror condition instead bonds
// the discs near the line to the mirror images of their neighbours, by the packing's own bond
// rule, so the lattice is the half of a mirror-symmetric one and uniform heating stays stress-free
// (docs/beam_model.md, "Mirror conditions").
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/lattice/lattice.hpp"
#include "tbc/solver/boundary.hpp"

namespace tbc {

/// For each mirror / mirror_coupled condition: the mirror bonds across its edge (pairs by
/// mirror_bond_pairs with the packing's gap tolerance), added to the lattice. Returns the number
/// of bonds added. InputError for a mirror condition on a set that is not an edge.
std::size_t add_mirror_conditions(Lattice& lat, const Packing& packing, const std::vector<BoundaryCondition>& bcs,
                                  const std::map<std::uint8_t, MicroMaterial>& materials);

}  // namespace tbc
