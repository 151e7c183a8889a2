// The packing: discs, their layer labels, boundary sets and the bond network.
// This is the contract between `pack` and `simulate`; its file schema is in docs/formats.md and is
// read and written only by tbc/io/packing_io.hpp. All lengths in metres.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tbc {

/// Layer labels of masks and particles (docs/formats.md). Pores (0) hold no particles.
enum LayerLabel : std::uint8_t { kPore = 0, kBondCoat = 1, kOxide = 2, kTopCoat = 3 };
/// Largest label a mask or packing may carry.
inline constexpr std::uint8_t kMaxLabel = 3;
/// "pore", "BC", "TGO", "TC"; throws InputError for an unknown label.
const char* layer_name(std::uint8_t label);
/// The boundary set names, in file order.
inline const std::vector<std::string> kBoundarySetNames = {"left", "right", "bottom", "top"};

/// Where the packing lives: its bounding box and the area that material occupies (pores excluded).
struct DomainInfo {
  std::string kind;         ///< "rectangle", "layered" or "mask"
  std::string description;  ///< human-readable source (mask file, interface curves)
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< bounding box [m]
  double material_area = 0;                           ///< area without pores [m^2]
};

/// The inputs of the generator, kept so that a packing says how it was made.
struct GeneratorInfo {
  std::uint64_t seed = 0;
  std::int64_t particles_requested = 0;
  double mean_radius = 0;               ///< [m]
  double radius_spread = 0.3;           ///< radii uniform in [(1-s) r_mean, (1+s) r_mean]
  double target_packing_fraction = 0.85;
  double target_coordination = 4.6;
  double gap_tolerance = 0;             ///< bonds kept where gap / min(r_i, r_j) <= this
  std::string version;                  ///< tool version that wrote it
};

/// Quality figures of a packing (docs/formats.md defines each).
struct PackingQuality {
  double packing_fraction = 0;          ///< disc area / material area
  double coordination = 0;              ///< 2 * bonds / particles
  double fabric_anisotropy = 0;         ///< |dev F|_Frobenius, F = <n (x) n> over bonds
  double max_overlap_ratio = 0;         ///< max (r_i + r_j - d) / min(r_i, r_j) over all pairs
  double mean_overlap_ratio = 0;        ///< mean over overlapping pairs
  std::int64_t isolated_particles = 0;  ///< particles with no bond
  std::int64_t components = 0;          ///< connected components of the bond graph
  std::int64_t min_bonds = 0;           ///< fewest bonds of any particle
  double bulk_packing_fraction = 0;     ///< over Delaunay triangles away from interfaces and edges
  double interface_packing_fraction = 0;///< over triangles touching an interface particle
  double bulk_coordination = 0;
  double interface_coordination = 0;    ///< mean bonds of particles with an interface bond
  std::int64_t interface_particles = 0;
  std::int64_t removed_particles = 0;   ///< dropped in pores or as disconnected fragments
};

/// A packing of discs with bonds. Structure of arrays, index = particle id.
struct Packing {
  std::vector<double> x, y, radius;         ///< centres and radii [m]
  std::vector<std::uint8_t> layer;          ///< LayerLabel per particle
  std::vector<float> label_purity;          ///< share of the disc's area carrying its label (mask domains; else empty)
  std::vector<std::int32_t> bond_i, bond_j; ///< bond end particles, bond_i < bond_j
  std::vector<std::uint8_t> bond_interface; ///< 1 where the two ends carry different labels
  std::map<std::string, std::vector<std::int32_t>> boundary;  ///< named sets of particle ids, sorted
  DomainInfo domain;
  GeneratorInfo generator;
  PackingQuality quality;

  std::size_t particles() const { return x.size(); }
  std::size_t bonds() const { return bond_i.size(); }
};

}  // namespace tbc
