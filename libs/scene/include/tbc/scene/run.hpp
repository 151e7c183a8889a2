// Running a scene: build the lattice from the packing and the materials, solve each output time
// quasi-statically (implicit: one factorisation reused; explicit: dynamic relaxation from the
// previous state), write HDF5 frames and probe series, return the summary figures.
// With an [effects] table the time loop of libs/effects runs instead (docs/effects.md): it walks
// only the effects listed; without one the loop is purely elastic and no effect code runs.
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tbc/scene/scene.hpp"

namespace tbc {

/// Runs the scene and writes `results` (HDF5, docs/formats.md "Results file") atomically.
/// Returns the summary (particles, bonds, solver, steps, seconds, ...).
nlohmann::json run_scene(const Scene& scene, const std::filesystem::path& results);

/// The lattice of a scene (materials resolved through the calibration when E and nu are given);
/// `micro_out`, if given, receives the beam parameters per layer it was built with.
Lattice scene_lattice(const Scene& scene, const Packing& packing,
                      std::map<std::uint8_t, MicroMaterial>* micro_out = nullptr);

}  // namespace tbc
