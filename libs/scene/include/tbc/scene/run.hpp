// Running a scene: build the lattice from the packing and the materials, solve each output time
// quasi-statically (implicit: one factorisation reused; explicit: dynamic relaxation from the
// previous state), write HDF5 frames and probe series, return the summary figures.
// Effects (issue 4) will hook into this loop between output times through the bonds' rest_length
// and eigen_axial; with none registered the loop is purely elastic.
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tbc/scene/scene.hpp"

namespace tbc {

/// Runs the scene and writes `results` (HDF5, docs/formats.md "Results file") atomically.
/// Returns the summary (particles, bonds, solver, steps, seconds, ...).
nlohmann::json run_scene(const Scene& scene, const std::filesystem::path& results);

/// The lattice of a scene (materials resolved through the calibration when E and nu are given).
Lattice scene_lattice(const Scene& scene, const Packing& packing);

}  // namespace tbc
