// The whole `pack` job as one call: discs over a domain, labels, boundary sets, bonds, quality.
#pragma once
#include "tbc/core/packing.hpp"
#include "tbc/packing/bond_network.hpp"
#include "tbc/packing/domain.hpp"
#include "tbc/packing/rcp.hpp"

namespace tbc {

struct PackOptions {
  RcpOptions rcp;              ///< particles = discs wanted on material (pores excluded)
  BondNetworkOptions bonds;
};

/// Packs the domain's bounding box, drops discs whose centre lies in a pore, bonds the rest,
/// keeps the largest bonded component, tags the boundary sets and computes the quality figures.
/// Throws InputError for impossible inputs.
Packing make_packing(const Domain& domain, const PackOptions& options);

}  // namespace tbc
