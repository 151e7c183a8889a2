// Quality figures of a packing (definitions in docs/formats.md, "Quality figures").
#pragma once
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/packing/bond_network.hpp"

namespace tbc {

/// Connected-component id of each particle in the bond graph (0 = largest component).
std::vector<int> bond_components(std::size_t particles, const std::vector<std::int32_t>& bi,
                                 const std::vector<std::int32_t>& bj, int* count);

/// Fills packing.quality from the packing, its Delaunay faces and the relaxation's overlaps.
/// `near_interface` flags the discs within a band of an interface (a geometric test, so that the
/// choice does not favour discs with many neighbours). Bulk figures exclude boundary discs and
/// those near an interface; interface figures cover the flagged discs and the faces touching them.
void compute_quality(Packing& packing, const BondNetwork& network, double max_overlap_ratio, double mean_overlap_ratio,
                     const std::vector<char>& near_interface);

/// Deviatoric (Frobenius) norm of the bond fabric tensor F = <n (x) n> (trace 1).
double fabric_anisotropy(const Packing& packing);

}  // namespace tbc
