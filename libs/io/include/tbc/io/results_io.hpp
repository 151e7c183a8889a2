// Reading and writing results files (HDF5, `simulate -o results.h5`). The schema is documented in
// docs/formats.md ("Results file") and lives here only: ResultsWriter writes it, ResultsFile reads
// and validates it. Frames are read lazily, one field at a time, so that memory stays flat over
// hundreds of frames. Optional fields (creep strain, sigma_zz, per-frame layer, temperature) are
// read when present; asking for one that is absent is an IoError naming the file, frame and field.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tbc/core/field_spec.hpp"

namespace tbc {

/// Root attribute `format` of a results file, and its schema version (2: every frame dataset
/// carries the attributes `unit` and `description`; 1: no field attributes).
inline constexpr const char* kResultsFormat = "tbc-results";
inline constexpr std::int64_t kResultsFormatVersion = 2;

/// The lattice's own frame fields, the one table of them: per particle ux, uy, theta, sxx, syy,
/// sxy, von_mises (required) and szz (plane strain); per bond bond_axial_force, bond_shear_force,
/// bond_moment. Effects declare theirs (Effect::output_fields) and the writer takes them with
/// ResultsWriter::declare_fields.
const std::vector<FieldSpec>& core_field_specs();

/// What files of format_version 1 held beyond the core fields, without attributes (creep strain,
/// growth strain, bond damage): the fallback of ResultsFile::field_spec for those files only.
const std::vector<FieldSpec>& version1_field_specs();

/// Reference particle data of a results file (index = particle id of the packing).
struct ResultsParticles {
  std::vector<double> x, y, radius;  ///< reference centres and radii [m]
  std::vector<std::uint8_t> layer;   ///< layer label at the start (1 BC, 2 TGO, 3 TC)
  std::size_t size() const { return x.size(); }
};

/// What is known of a frame without reading its arrays.
struct FrameInfo {
  double time = 0;                     ///< [s]
  double load_factor = 0;              ///< load function value at `time`
  std::optional<double> temperature;   ///< uniform temperature [degC], when the run has one
};

/// One frame's arrays, as read.
struct Frame {
  std::size_t index = 0;
  FrameInfo info;
  std::map<std::string, std::vector<double>> fields;  ///< per-particle float64 fields read
  std::vector<std::uint8_t> layer;  ///< per-frame layer labels (after TGO growth); else the initial ones
  /// The field `name`; IoError naming the frame and the field (and those present) if not read.
  const std::vector<double>& field(const std::string& name) const;
  bool has(const std::string& name) const { return fields.count(name) > 0; }
};

/// A probe's time series (one value per frame). Recovered probes (fit_radius > 0): the stress
/// series sxx, syy, sxy (szz) are the values recovered at (x, y) by `fit` over the particles of the
/// probe's layer within fit_radius (tbc/lattice/stress_recovery.hpp), "se_<c>" their standard
/// errors, "fit_count" the particles fitted, von_mises that of the recovered stress; "mean_<c>"
/// the disc mean below. Averaged probes (radius > 0): the mean over the particles of the probe's
/// layer (the frame's labels) whose reference centres lie within `radius` of (x, y) (files
/// without a fit hold it as the stress series themselves; ux, uy always); "count" holds how many
/// at each frame and "scatter_<series>" their standard deviation (divided by count). Where count
/// (fit_count) = 0 the values are written as 0 and mean nothing: a reader must check it. radius
/// = 0: a file of the first simulate versions, the series of the single nearest particle.
struct ProbeSeries {
  std::string name;
  std::int64_t particle = -1;  ///< nearest particle id
  double x = 0, y = 0;         ///< requested point [m]
  std::map<std::string, std::vector<double>> series;  ///< "time" [s], "ux", ..., "von_mises", "count", "scatter_sxx", ...
  double radius = 0;           ///< averaging radius [m]; 0: nearest particle only
  std::int64_t layer = 0;      ///< layer label averaged (1 BC, 2 TGO, 3 TC); 0: not recorded
  /// The recovery of the stress series (mean | linear | quadratic) and its radius [m]; 0 and
  /// empty: a file whose stress series are the disc means.
  double fit_radius = 0;
  std::string fit;
};

/// One effect of the run and its resolved parameters (/effects/<k>_<name>, in the scene's order):
/// each parameter's key and its value as logged, with its unit ("6.2e-12 1/(Pa^n s)", "'stress'",
/// "true"). A run without effects has none; a file of the first simulate versions too.
struct ResultsEffect {
  std::string name;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< (key, "value unit")
};

/// An open, validated results file. Cheap to construct (reads the particles and frame
/// attributes only); frame arrays are read on demand.
class ResultsFile {
 public:
  /// Opens and validates `path`: an HDF5 file with root `format` = tbc-results (or `tool` =
  /// simulate), /particles of equal lengths and frames 0..frames-1 each with time and load_factor.
  /// Throws IoError naming the file and what is wrong.
  explicit ResultsFile(const std::filesystem::path& path);
  ~ResultsFile();
  ResultsFile(ResultsFile&&) noexcept;
  ResultsFile& operator=(ResultsFile&&) noexcept;

  const std::filesystem::path& path() const { return path_; }
  const ResultsParticles& particles() const { return particles_; }
  std::size_t frames() const { return info_.size(); }
  const FrameInfo& frame_info(std::size_t k) const;
  /// Root attribute (string) such as tool, version, solver; empty when absent.
  std::string attribute(const std::string& name) const;
  /// Out-of-plane thickness [m] (root attribute), 1 when absent.
  double thickness() const;
  /// True when every frame carries a temperature.
  bool has_temperature() const;

  /// The declaration of dataset `name` of frame k (per bond: under bonds/): its unit, description
  /// and non_negative from the dataset's attributes; for a file without them (format_version 1)
  /// from core_field_specs(), else version1_field_specs(), else unit "" (not recorded). IoError
  /// naming the file, frame and field when the frame has no such dataset.
  FieldSpec field_spec(std::size_t k, const std::string& name, FieldSpec::Site site = FieldSpec::Site::kParticle) const;
  /// Names of the float64 per-particle fields of frame k, sorted.
  std::vector<std::string> fields(std::size_t k) const;
  bool has_field(std::size_t k, const std::string& name) const;
  /// Reads one field of frame k. IoError "FILE: frame K has no field 'NAME' (fields: ...)".
  std::vector<double> read_field(std::size_t k, const std::string& name) const;
  /// Reads the fields named (all of the frame's when `names` is empty) and the frame's layers.
  Frame read_frame(std::size_t k, const std::vector<std::string>& names = {}) const;
  /// Names of the per-bond float64 fields of frame k (/frames/<k>/bonds/<name>: bond_axial_force
  /// [N], bond_shear_force [N], bond_moment [N m], in the packing's bond order), sorted; often none.
  std::vector<std::string> bond_fields(std::size_t k) const;
  /// Reads one per-bond field; IoError naming the file, frame and field if absent.
  std::vector<double> read_bond_field(std::size_t k, const std::string& name) const;
  /// Layer labels at frame k (the frame's own `layer` dataset when present, else the initial).
  std::vector<std::uint8_t> layer(std::size_t k) const;

  /// Frame selector: "last", "first", an index "K", or "time=T" (the nearest frame to T seconds).
  /// IoError/InputError naming the file and the selector if no such frame.
  std::size_t select_frame(const std::string& selector) const;
  /// Index of the frame nearest to time t [s].
  std::size_t nearest_frame(double t) const;

  std::vector<std::string> probe_names() const;
  /// The effects of the run in the scene's order, parameters by key (sorted); empty when none.
  std::vector<ResultsEffect> effects() const;
  /// IoError naming the probe (and those present) if absent.
  ProbeSeries read_probe(const std::string& name) const;

 private:
  void check_frame(std::size_t k) const;
  std::filesystem::path path_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ResultsParticles particles_;
  std::vector<FrameInfo> info_;
};

/// Opens and validates a results file (same as the constructor).
ResultsFile read_results(const std::filesystem::path& path);

/// Spooling of a long run's frames (simulate): each frame is written at once, atomically, as a
/// complete one-frame results file `<target>.frames/frame_<k>.h5` (six digits), so that a crash
/// or a kill leaves every frame finished before it readable by any tool. commit() gathers them
/// into the target (frame k of the target is frame 0 of file k) and removes the folder.
struct ResultsSpool {
  bool enabled = false;
  /// Continue an interrupted run: frames 0..resume_frames-1 must be in the folder (checked);
  /// later ones, written after the checkpoint, are removed and written again.
  bool resume = false;
  std::size_t resume_frames = 0;
};

/// Writes a results file in the schema above, frame by frame (nothing is kept in memory but the
/// open file, or with a spool the probes), atomically: the data go to a temporary file that
/// commit() fsyncs and renames. If the writer is destroyed without commit() the temporary file is
/// removed and no output is left; a spool keeps its complete frames (for a resume).
class ResultsWriter {
 public:
  /// Root attributes such as solver, kinematics, version: written as strings. `thickness` [m].
  /// `effects`: the run's effects and their resolved parameters (the /effects group).
  ResultsWriter(const std::filesystem::path& target, const ResultsParticles& particles, double thickness,
                const std::map<std::string, std::string>& attributes = {}, const ResultsSpool& spool = {},
                const std::vector<ResultsEffect>& effects = {});
  ~ResultsWriter();
  /// The spool folder of a target: "<target>.frames".
  static std::filesystem::path spool_folder(const std::filesystem::path& target);
  /// Refuses (InputError naming the folder and the first foreign entry) a spool folder of
  /// `target` that holds anything besides simulate's own frame files: only those are removed.
  static void check_spool(const std::filesystem::path& target);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  /// Declares fields beyond the core ones (the effects' Effect::output_fields), before the first
  /// frame. InputError for a name declared twice or a core field's name.
  void declare_fields(const std::vector<FieldSpec>& specs);
  /// Appends frame `frames()`; `fields` must hold every required field, each of N values, and
  /// only declared ones (core or declare_fields), each then written with its unit and description;
  /// `layer` (N labels) only when layers changed (TGO growth); `bond_fields` (each M values, the
  /// packing's bond order) when the run has them. InputError naming what is wrong.
  void write_frame(const FrameInfo& info, const std::map<std::string, std::vector<double>>& fields,
                   const std::vector<std::uint8_t>& layer = {},
                   const std::map<std::string, std::vector<double>>& bond_fields = {});
  /// With a spool, a frame's file is written on a second thread while the caller goes on (one
  /// frame in flight; the next write_frame, flush and commit wait for it and rethrow its error).
  /// flush: every frame given so far is in the spool (before a checkpoint counts them).
  void flush();
  /// Writes a probe's series (each of `frames()` values, "time" among them).
  void write_probe(const ProbeSeries& probe);
  std::size_t frames() const { return frames_; }
  /// Writes the frame count, closes, fsyncs and renames the file onto the target.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t particles_ = 0, frames_ = 0;
};

}  // namespace tbc
