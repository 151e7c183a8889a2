// Running a scene: build the lattice from the packing and the materials, solve each output time
// quasi-statically (implicit: one factorisation reused; explicit: dynamic relaxation from the
// previous state), write HDF5 frames and probe series, return the summary figures.
// With an [effects] table the time loop of libs/effects runs instead (docs/effects.md): it walks
// only the effects listed; without one the loop is purely elastic and no effect code runs.
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tbc/core/archive.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/scene/scene.hpp"

namespace tbc {

/// Where a run writes and from what it continues.
struct RunOptions {
  std::filesystem::path results;     ///< the results file (HDF5)
  std::filesystem::path checkpoint;  ///< checkpoint file; empty: default_checkpoint_path(results)
  const Archive* resume = nullptr;   ///< continue this checkpoint (read_checkpoint): same scene and packing
};

/// Runs the scene and writes `results` (HDF5, docs/formats.md "Results file") atomically.
/// Frames are spooled as they are finished (ResultsSpool: `<results>.frames/`, each a complete
/// one-frame results file) and gathered into `results` at the end. Checkpoints ([checkpoint]
/// every_steps / every_minutes, and always on SIGINT / SIGTERM, which then end the run with
/// Interrupted) go to the checkpoint path, the one before kept as `*.prev.h5`; both are removed
/// when the run completes. A NumericalError names the last good checkpoint.
/// Returns the summary (particles, bonds, solver, steps, seconds, ...).
nlohmann::json run_scene(const Scene& scene, const RunOptions& run);
nlohmann::json run_scene(const Scene& scene, const std::filesystem::path& results);

/// "<results stem>.checkpoint.h5" beside the results file; the previous one: "*.checkpoint.prev.h5".
std::filesystem::path default_checkpoint_path(const std::filesystem::path& results);

/// Lists in `plan` what a scene run reads (the scene and the files it names) and writes (results,
/// spool folder, checkpoints; docs/refusals.md).
void plan_run_paths(OutputPlan& plan, const Scene& scene, const RunOptions& run);
/// Refuses at once (InputError) a checkpoint path or spool folder of the run that holds files
/// that are not simulate's own; run_scene checks the same again before it removes anything.
void check_run_outputs(const RunOptions& run);
/// Refuses (InputError naming the file) a file at `checkpoint` or its previous-checkpoint path
/// that is not a checkpoint: the only files a run replaces or removes there.
void check_checkpoint_paths(const std::filesystem::path& checkpoint);
std::filesystem::path previous_checkpoint_path(const std::filesystem::path& checkpoint);

/// The lattice of a scene (materials resolved through the calibration when E and nu are given);
/// `micro_out`, if given, receives the beam parameters per layer it was built with.
Lattice scene_lattice(const Scene& scene, const Packing& packing,
                      std::map<std::uint8_t, MicroMaterial>* micro_out = nullptr);

/// Omega_i of Zhou's stress for the scene's stress_volume (every output stress and the creep law).
/// With "laguerre_load_centres" the cells of the particles of each box side that carries a load
/// or a fixed, symmetry, coupled or prescribed condition end at their centres.
std::vector<double> zhou_areas(const Scene& scene, const Lattice& lat);

}  // namespace tbc
