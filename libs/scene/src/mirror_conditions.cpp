// Mirror conditions: packing-side pair selection (CGAL, libs/packing) + lattice-side bonds.
#include "tbc/scene/mirror_conditions.hpp"

#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/packing/bond_network.hpp"

namespace tbc {

std::size_t add_mirror_conditions(Lattice& lat, const Packing& packing, const std::vector<BoundaryCondition>& bcs,
                                  const std::map<std::uint8_t, MicroMaterial>& materials) {
  std::size_t added = 0;
  for (const BoundaryCondition& bc : bcs) {
    if (bc.kind != BcKind::kMirror && bc.kind != BcKind::kMirrorCoupled) continue;
    int axis = 0;
    double coord = 0;
    if (bc.set == "left") coord = lat.x_min;
    else if (bc.set == "right") coord = lat.x_max;
    else if (bc.set == "bottom") axis = 1, coord = lat.y_min;
    else if (bc.set == "top") axis = 1, coord = lat.y_max;
    else throw InputError("boundary condition on \"" + bc.set + "\": a mirror condition needs an edge set (left, right, bottom, top)");
    const auto pairs = mirror_bond_pairs(packing.x, packing.y, packing.radius, axis, coord,
                                         packing.generator.gap_tolerance);
    if (pairs.empty())
      throw InputError("boundary condition on \"" + bc.set + "\": no disc lies close enough to the edge to bond to its mirror image");
    add_mirror_bonds(lat, materials, bc.set, bc.kind == BcKind::kMirrorCoupled, pairs);
    std::ostringstream os;
    os << "mirror " << bc.set << ": " << pairs.size() << " bonds to mirror images";
    log_info(os.str());
    added += pairs.size();
  }
  return added;
}

}  // namespace tbc
