// ParaView files of a results file: one VTK XML PolyData (.vtp) per frame, particles as points,
// bonds (from the packing, when given) as lines, tied together by a .pvd time series with the
// physical times. Appended binary data, zlib compressed; every file written atomically.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/io/results_io.hpp"

namespace tbc::post {

/// Options of the ParaView export.
struct VtkOptions {
  const Packing* packing = nullptr;  ///< adds boundary_flags and the bonds (lines); may be null
  bool bonds = true;                 ///< write the bond lines when a packing is given
  double halo_radius = 0;            ///< > 0: add halo_sxx, halo_syy, halo_sxy (halo.hpp) [m]
};

/// Writes frame k of `results` to `path` (.vtp). Point arrays: radius [m], layer,
/// boundary_flags (with a packing), displacement (3 comp.) [m], theta [rad], stress (9 comp.,
/// row-major 3x3, zz = szz or 0) [Pa], von_mises, s1, s2 [Pa], the optional stored fields (creep
/// strain, ...) as they are; field data: time [s], load_factor, temperature [degC] when present.
/// Cell arrays of the bond lines (with a packing): interface (0/1), material (layer of both ends,
/// 0 across), layer_pair (10 min + max of the two ends' layers: 11 BC-BC, 12 BC-TGO, 23 TGO-TC,
/// 33 TC-TC, ...; all from the frame's layers), and the frame's per-bond fields as stored
/// (bond_axial_force [N], bond_shear_force [N], bond_moment [N m]) when the run wrote them; a
/// run without them gives lines with interface, material and layer_pair only. InputError naming
/// the file, frame and field when a bond field's length is not the packing's bond count.
void write_frame_vtp(const std::filesystem::path& path, const ResultsFile& results, std::size_t k,
                     const VtkOptions& options = {});

/// One entry of a .pvd collection.
struct PvdEntry {
  double time = 0;   ///< [s]
  std::string file;  ///< path relative to the .pvd
};
/// Writes a ParaView collection (.pvd) atomically.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

/// The .vtp of frame k beside `pvd`: <stem>_<k>.vtp, k zero-padded to 4 digits.
std::filesystem::path frame_vtp_path(const std::filesystem::path& pvd, std::size_t k);

/// Writes the frames listed (all when empty) as <stem>_<k>.vtp beside `pvd` (stem = the pvd's
/// name without extension, k zero-padded to 4 digits) and then the .pvd. Reads one frame at a
/// time. Returns the .vtp paths written.
std::vector<std::filesystem::path> write_time_series(const std::filesystem::path& pvd, const ResultsFile& results,
                                                     const VtkOptions& options = {},
                                                     const std::vector<std::size_t>& frames = {});

}  // namespace tbc::post
