// Results file (HDF5) reader and writer: the one place that knows the schema of docs/formats.md,
// "Results file". The reader validates the header and frame attributes on open and reads arrays
// lazily; group listings use the HDF5 C API directly (H5Literate), the rest goes through tbc::h5.
#include "tbc/io/results_io.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <future>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/io/h5.hpp"

namespace tbc {
namespace {

std::string frame_group(std::size_t k) { return "/frames/" + std::to_string(k); }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

const FieldSpec* find_spec(const std::vector<FieldSpec>& specs, const std::string& name, FieldSpec::Site site) {
  for (const auto& s : specs)
    if (name == s.name && s.site == site) return &s;
  return nullptr;
}

/// Names of the members of a group that are 1-D datasets of class `cls` (H5T_FLOAT / H5T_INTEGER).
std::vector<std::string> list_datasets(hid_t file, const std::string& group, H5T_class_t cls) {
  std::vector<std::string> names;
  hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  if (g < 0) return names;
  struct Ctx {
    std::vector<std::string>* names;
    H5T_class_t cls;
  } ctx{&names, cls};
  auto cb = [](hid_t gid, const char* name, const H5L_info_t*, void* data) -> herr_t {
    auto* c = static_cast<Ctx*>(data);
    hid_t ds = H5Dopen2(gid, name, H5P_DEFAULT);
    if (ds < 0) return 0;  // a subgroup: skip
    hid_t t = H5Dget_type(ds);
    if (H5Tget_class(t) == c->cls) c->names->push_back(name);
    H5Tclose(t);
    H5Dclose(ds);
    return 0;
  };
  H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &ctx);
  H5Gclose(g);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> list_groups(hid_t file, const std::string& group) {
  std::vector<std::string> names;
  hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  if (g < 0) return names;
  auto cb = [](hid_t gid, const char* name, const H5L_info_t*, void* data) -> herr_t {
    hid_t o = H5Oopen(gid, name, H5P_DEFAULT);
    if (o < 0) return 0;
    if (H5Iget_type(o) == H5I_GROUP) static_cast<std::vector<std::string>*>(data)->push_back(name);
    H5Oclose(o);
    return 0;
  };
  H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &names);
  H5Gclose(g);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

// ---
const std::vector<FieldSpec>& core_field_specs() {
  using S = FieldSpec::Site;
  static const std::vector<FieldSpec> specs = {
      {"ux", "m", "displacement along x", S::kParticle, {}, true, false},
      {"uy", "m", "displacement along y", S::kParticle, {}, true, false},
      {"theta", "rad", "rotation", S::kParticle, {}, true, false},
      {"sxx", "Pa", "Zhou stress xx", S::kParticle, {}, true, false},
      {"syy", "Pa", "Zhou stress yy", S::kParticle, {}, true, false},
      {"sxy", "Pa", "Zhou stress xy", S::kParticle, {}, true, false},
      {"von_mises", "Pa", "von Mises stress", S::kParticle, {}, true, true},
      {"szz", "Pa", "out-of-plane stress (plane strain)", S::kParticle, {}, false, false},
      {"bond_axial_force", "N", "bond axial force, tension positive", S::kBond, {}, false, false},
      {"bond_shear_force", "N", "bond shear force", S::kBond, {}, false, false},
      {"bond_moment", "N m", "bond midpoint bending moment", S::kBond, {}, false, false},
  };
  return specs;
}

const std::vector<FieldSpec>& version1_field_specs() {
  using S = FieldSpec::Site;
  static const std::vector<FieldSpec> specs = {
      {"creep_exx", "1", "creep strain xx", S::kParticle, {}, false, false},
      {"creep_eyy", "1", "creep strain yy", S::kParticle, {}, false, false},
      {"creep_exy", "1", "creep strain xy (tensor component)", S::kParticle, {}, false, false},
      {"creep_ezz", "1", "creep strain zz", S::kParticle, {}, false, false},
      {"creep_eq", "1", "equivalent (von Mises) creep strain", S::kParticle, {}, false, true},
      {"growth_exx", "1", "oxide growth strain xx", S::kParticle, {}, false, false},
      {"growth_eyy", "1", "oxide growth strain yy", S::kParticle, {}, false, false},
      {"growth_exy", "1", "oxide growth strain xy (tensor component)", S::kParticle, {}, false, false},
      {"bond_damage", "1", "bond damage D", S::kBond, {}, false, true},
      {"bond_broken", "1", "1 where the bond is broken, else 0", S::kBond, {}, false, true},
  };
  return specs;
}

// ---
const std::vector<double>& Frame::field(const std::string& name) const {
  auto it = fields.find(name);
  if (it != fields.end()) return it->second;
  std::vector<std::string> have;
  for (const auto& [n, v] : fields) have.push_back(n);
  throw IoError("frame " + std::to_string(index) + " has no field '" + name + "' (fields read: " + join(have) + ")");
}

struct ResultsFile::Impl {
  h5::File file;
  hid_t raw = -1;  // a second read-only handle for group listings
  explicit Impl(h5::File f) : file(std::move(f)) {}
  ~Impl() {
    if (raw >= 0) H5Fclose(raw);
  }
};

ResultsFile::ResultsFile(const std::filesystem::path& path) : path_(path) {
  const std::string f = path.string();
  if (!std::filesystem::exists(path)) throw IoError(f + ": file does not exist");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw IoError(f + ": not a results file (not HDF5; expected the output of simulate)");
  impl_ = std::make_unique<Impl>(h5::File::open_read(path));
  impl_->raw = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  h5::File& h = impl_->file;
  // Format: the tag of ResultsWriter, or the `tool` attribute of the first simulate versions.
  std::string fmt = h.has_attribute("/", "format") ? h.read_string("/", "format") : "";
  const std::string tool = h.has_attribute("/", "tool") ? h.read_string("/", "tool") : "";
  if (fmt != kResultsFormat && !(fmt.empty() && tool == "simulate"))
    throw IoError(f + ": not a results file (root attribute format = '" + fmt + "'" +
                  (fmt == "tbc-packing" ? ", a packing file" : "") + "; expected '" + kResultsFormat + "', written by simulate)");
  if (!fmt.empty() && h.has_attribute("/", "format_version") && h.read_int("/", "format_version") > kResultsFormatVersion)
    throw IoError(f + ": results format_version " + std::to_string(h.read_int("/", "format_version")) +
                  " is newer than this reader (" + std::to_string(kResultsFormatVersion) + ")");
  for (const char* d : {"/particles/x", "/particles/y", "/particles/radius", "/particles/layer"})
    if (!h.has(d)) throw IoError(f + ": not a results file (missing dataset " + std::string(d) + ")");
  particles_.x = h.read<double>("/particles/x");
  particles_.y = h.read<double>("/particles/y");
  particles_.radius = h.read<double>("/particles/radius");
  particles_.layer = h.read<std::uint8_t>("/particles/layer");
  const std::size_t n = particles_.x.size();
  if (particles_.y.size() != n || particles_.radius.size() != n || particles_.layer.size() != n)
    throw IoError(f + ": /particles/x, y, radius and layer differ in length");
  // Frames 0..frames-1: the count from the root attribute, else the groups present.
  std::size_t nf = 0;
  if (h.has_attribute("/", "frames")) {
    const auto v = h.read_int("/", "frames");
    if (v < 0) throw IoError(f + ": root attribute frames = " + std::to_string(v) + ": must be >= 0");
    // The count is checked against the groups before anything is sized by it (frames = 1e12 in
    // a damaged file would otherwise end in bad_alloc).
    std::size_t present = 0;
    while (present < std::size_t(v) && h.has(frame_group(present))) ++present;
    if (present < std::size_t(v))
      throw IoError(f + ": missing frame " + std::to_string(present) + " (" + frame_group(present) + "; the file says frames = " +
                    std::to_string(v) + ", and holds " + std::to_string(present) + " frame group(s))");
    nf = std::size_t(v);
  } else {
    while (h.has(frame_group(nf))) ++nf;
  }
  info_.resize(nf);
  for (std::size_t k = 0; k < nf; ++k) {
    const std::string g = frame_group(k);
    if (!h.has(g)) throw IoError(f + ": missing frame " + std::to_string(k) + " (" + g + "; the file says frames = " + std::to_string(nf) + ")");
    info_[k].time = h.read_double(g, "time");
    info_[k].load_factor = h.has_attribute(g, "load_factor") ? h.read_double(g, "load_factor") : 0.0;
    if (h.has_attribute(g, "temperature")) info_[k].temperature = h.read_double(g, "temperature");
  }
}

ResultsFile::~ResultsFile() = default;
ResultsFile::ResultsFile(ResultsFile&&) noexcept = default;
ResultsFile& ResultsFile::operator=(ResultsFile&&) noexcept = default;

ResultsFile read_results(const std::filesystem::path& path) { return ResultsFile(path); }

void ResultsFile::check_frame(std::size_t k) const {
  if (k >= frames())
    throw IoError(path_.string() + ": no frame " + std::to_string(k) +
                  (frames() ? " (frames 0.." + std::to_string(frames() - 1) + ")" : " (the file holds no frames)"));
}

const FrameInfo& ResultsFile::frame_info(std::size_t k) const {
  check_frame(k);
  return info_[k];
}

std::string ResultsFile::attribute(const std::string& name) const {
  const h5::File& h = impl_->file;
  if (!h.has_attribute("/", name)) return "";
  try {
    return h.read_string("/", name);
  } catch (const IoError&) {
    return "";
  }
}

double ResultsFile::thickness() const {
  return impl_->file.has_attribute("/", "thickness") ? impl_->file.read_double("/", "thickness") : 1.0;
}

bool ResultsFile::has_temperature() const {
  if (info_.empty()) return false;
  return std::all_of(info_.begin(), info_.end(), [](const FrameInfo& i) { return i.temperature.has_value(); });
}

std::vector<std::string> ResultsFile::fields(std::size_t k) const {
  check_frame(k);
  return list_datasets(impl_->raw, frame_group(k), H5T_FLOAT);
}

bool ResultsFile::has_field(std::size_t k, const std::string& name) const {
  check_frame(k);
  if (name.empty() || name.find('/') != std::string::npos) return false;
  const std::vector<std::string> have = fields(k);
  return std::find(have.begin(), have.end(), name) != have.end();
}

std::vector<double> ResultsFile::read_field(std::size_t k, const std::string& name) const {
  check_frame(k);
  const std::string d = frame_group(k) + "/" + name;
  // A field is a float dataset directly in the frame's group: an empty name, a path ("a/b") or a
  // group ("bonds") is "no field", like a name that is not there.
  const std::vector<std::string> have = fields(k);
  if (std::find(have.begin(), have.end(), name) == have.end()) {
    const FieldSpec* s = find_spec(core_field_specs(), name, FieldSpec::Site::kParticle);
    if (!s) s = find_spec(version1_field_specs(), name, FieldSpec::Site::kParticle);
    throw IoError(path_.string() + ": frame " + std::to_string(k) + " has no field '" + name + "'" +
                  (s && !s->required ? " (optional: " + s->description + "; the run did not write it)" : "") +
                  "; fields: " + join(have));
  }
  auto v = impl_->file.read<double>(d);
  if (v.size() != particles_.size())
    throw IoError(path_.string() + ": " + d + " has " + std::to_string(v.size()) + " values, expected " +
                  std::to_string(particles_.size()) + " (one per particle)");
  return v;
}

FieldSpec ResultsFile::field_spec(std::size_t k, const std::string& name, FieldSpec::Site site) const {
  check_frame(k);
  const bool bond = site == FieldSpec::Site::kBond;
  const std::vector<std::string> have = bond ? bond_fields(k) : fields(k);
  if (std::find(have.begin(), have.end(), name) == have.end()) {
    if (bond) read_bond_field(k, name);  // both throw the messages of a missing field
    else read_field(k, name);
  }
  if (std::find(have.begin(), have.end(), name) == have.end())
    throw IoError(path_.string() + ": frame " + std::to_string(k) + " has no " + (bond ? "bond field '" : "field '") + name +
                  "'; " + (bond ? "bond fields: " : "fields: ") + join(have));
  const std::string d = frame_group(k) + (bond ? "/bonds/" : "/") + name;
  const h5::File& h = impl_->file;
  if (h.has_attribute(d, "unit")) {  // format_version 2: the file says
    FieldSpec s;
    s.name = name, s.site = site;
    s.unit = h.read_string(d, "unit");
    if (h.has_attribute(d, "description")) s.description = h.read_string(d, "description");
    s.non_negative = h.has_attribute(d, "non_negative") && h.read_int(d, "non_negative") != 0;
    const FieldSpec* core = find_spec(core_field_specs(), name, site);
    s.required = core && core->required;
    return s;
  }
  if (const FieldSpec* s = find_spec(core_field_specs(), name, site)) return *s;
  if (const FieldSpec* s = find_spec(version1_field_specs(), name, site)) return *s;
  FieldSpec s;
  s.name = name, s.site = site;
  s.description = "(no unit recorded)";
  return s;
}

std::vector<std::string> ResultsFile::bond_fields(std::size_t k) const {
  check_frame(k);
  return list_datasets(impl_->raw, frame_group(k) + "/bonds", H5T_FLOAT);
}

std::vector<double> ResultsFile::read_bond_field(std::size_t k, const std::string& name) const {
  check_frame(k);
  const std::string d = frame_group(k) + "/bonds/" + name;
  const std::vector<std::string> have = bond_fields(k);
  if (std::find(have.begin(), have.end(), name) == have.end())
    throw IoError(path_.string() + ": frame " + std::to_string(k) + " has no bond field '" + name + "'; bond fields: " + join(bond_fields(k)));
  return impl_->file.read<double>(d);
}

std::vector<std::uint8_t> ResultsFile::layer(std::size_t k) const {
  check_frame(k);
  const std::string d = frame_group(k) + "/layer";
  if (!impl_->file.has(d)) return particles_.layer;
  auto v = impl_->file.read<std::uint8_t>(d);
  if (v.size() != particles_.size()) throw IoError(path_.string() + ": " + d + ": expected one label per particle");
  return v;
}

Frame ResultsFile::read_frame(std::size_t k, const std::vector<std::string>& names) const {
  Frame fr;
  fr.index = k;
  fr.info = frame_info(k);
  for (const auto& n : names.empty() ? fields(k) : names) fr.fields[n] = read_field(k, n);
  fr.layer = layer(k);
  return fr;
}

std::size_t ResultsFile::nearest_frame(double t) const {
  if (info_.empty()) throw IoError(path_.string() + ": the file holds no frames");
  std::size_t best = 0;
  for (std::size_t k = 1; k < info_.size(); ++k)
    if (std::abs(info_[k].time - t) < std::abs(info_[best].time - t)) best = k;
  return best;
}

std::size_t ResultsFile::select_frame(const std::string& sel) const {
  if (info_.empty()) throw IoError(path_.string() + ": the file holds no frames");
  if (sel == "last") return frames() - 1;
  if (sel == "first") return 0;
  if (sel.rfind("time=", 0) == 0) {
    std::istringstream in(sel.substr(5));
    double t = 0;
    if (!(in >> t) || !in.eof()) throw InputError("--frame '" + sel + "': expected time=T with T in seconds");
    return nearest_frame(t);
  }
  std::size_t pos = 0;
  long long k = -1;
  try {
    k = std::stoll(sel, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != sel.size() || sel.empty() || k < 0)
    throw InputError("--frame '" + sel + "': expected last, first, a frame index K or time=T [s]");
  check_frame(std::size_t(k));
  return std::size_t(k);
}

std::vector<std::string> ResultsFile::probe_names() const { return list_groups(impl_->raw, "/probes"); }

std::vector<ResultsEffect> ResultsFile::effects() const {
  const h5::File& h = impl_->file;
  std::vector<std::pair<long, std::string>> groups;  // "<k>_<name>", in k order
  for (const auto& g : list_groups(impl_->raw, "/effects")) {
    char* end = nullptr;
    const long k = std::strtol(g.c_str(), &end, 10);
    if (end == g.c_str() || *end != '_')
      throw IoError(path_.string() + ": /effects/" + g + ": expected a group named <index>_<effect>");
    groups.emplace_back(k, g);
  }
  std::sort(groups.begin(), groups.end());
  std::vector<ResultsEffect> out;
  for (const auto& [k, g] : groups) {
    const std::string path = "/effects/" + g;
    ResultsEffect e;
    e.name = h.has_attribute(path, "effect") ? h.read_string(path, "effect") : g.substr(g.find('_') + 1);
    for (const auto& a : h.attributes(path))
      if (a != "effect") e.parameters.emplace_back(a, h.read_string(path, a));
    out.push_back(std::move(e));
  }
  return out;
}

ProbeSeries ResultsFile::read_probe(const std::string& name) const {
  const std::string g = "/probes/" + name;
  const h5::File& h = impl_->file;
  if (!h.has(g)) throw IoError(path_.string() + ": no probe '" + name + "' (probes: " + join(probe_names()) + ")");
  ProbeSeries p;
  p.name = name;
  if (h.has_attribute(g, "particle")) p.particle = h.read_int(g, "particle");
  if (h.has_attribute(g, "x")) p.x = h.read_double(g, "x");
  if (h.has_attribute(g, "y")) p.y = h.read_double(g, "y");
  if (h.has_attribute(g, "radius")) p.radius = h.read_double(g, "radius");
  if (h.has_attribute(g, "layer")) p.layer = h.read_int(g, "layer");
  if (h.has_attribute(g, "fit_radius")) p.fit_radius = h.read_double(g, "fit_radius");
  if (h.has_attribute(g, "fit")) p.fit = h.read_string(g, "fit");
  for (const auto& s : list_datasets(impl_->raw, g, H5T_FLOAT)) {
    p.series[s] = h.read<double>(g + "/" + s);
    if (p.series[s].size() != frames())
      throw IoError(path_.string() + ": " + g + "/" + s + " has " + std::to_string(p.series[s].size()) +
                    " values, expected one per frame (" + std::to_string(frames()) + ")");
  }
  if (!p.series.count("time")) throw IoError(path_.string() + ": probe '" + name + "' has no time series (" + g + "/time)");
  return p;
}

// ---
namespace {

void write_header(h5::File& h, const ResultsParticles& p, double thickness, const std::map<std::string, std::string>& attributes,
                  const std::vector<ResultsEffect>& effects) {
  h.write_attribute("/", "format", std::string(kResultsFormat));
  h.write_attribute("/", "format_version", kResultsFormatVersion);
  h.write_attribute("/", "tool", std::string("simulate"));
  h.write_attribute("/", "thickness", thickness);
  for (const auto& [k, v] : attributes) h.write_attribute("/", k, v);
  h.write("/particles/x", p.x);
  h.write("/particles/y", p.y);
  h.write("/particles/radius", p.radius);
  h.write("/particles/layer", p.layer);
  h.ensure_group("/effects");
  for (std::size_t k = 0; k < effects.size(); ++k) {
    const ResultsEffect& e = effects[k];
    const std::string g = "/effects/" + std::to_string(k) + "_" + e.name;
    h.ensure_group(g);
    h.write_attribute(g, "effect", e.name);
    for (const auto& [key, value] : e.parameters) {
      if (key == "effect" || key.empty()) throw InputError(h.name() + ": effect " + e.name + ": bad parameter name '" + key + "'");
      h.write_attribute(g, key, value);
    }
  }
  h.ensure_group("/frames");
}

/// The dataset `d` of field spec `s`, with its unit and description as attributes.
void write_field(h5::File& h, const std::string& d, const std::vector<double>& v, const FieldSpec& s) {
  h.write(d, v);
  h.write_attribute(d, "unit", s.unit);
  h.write_attribute(d, "description", s.description);
  if (s.non_negative) h.write_attribute(d, "non_negative", std::int64_t(1));
}

void write_frame_group(h5::File& h, const std::string& g, const FrameInfo& info,
                       const std::map<std::string, std::vector<double>>& fields, const std::vector<std::uint8_t>& layer,
                       const std::map<std::string, std::vector<double>>& bond_fields, const std::vector<FieldSpec>& specs) {
  for (const auto& [name, v] : fields) write_field(h, g + "/" + name, v, *find_spec(specs, name, FieldSpec::Site::kParticle));
  if (!layer.empty()) h.write(g + "/layer", layer);
  for (const auto& [name, v] : bond_fields) write_field(h, g + "/bonds/" + name, v, *find_spec(specs, name, FieldSpec::Site::kBond));
  h.ensure_group(g);
  h.write_attribute(g, "time", info.time);
  h.write_attribute(g, "load_factor", info.load_factor);
  if (info.temperature) h.write_attribute(g, "temperature", *info.temperature);
}

void write_probe_group(h5::File& h, const ProbeSeries& p) {
  const std::string g = "/probes/" + p.name;
  for (const auto& [s, v] : p.series) h.write(g + "/" + s, v);
  h.write_attribute(g, "particle", p.particle);
  h.write_attribute(g, "x", p.x);
  h.write_attribute(g, "y", p.y);
  if (p.radius > 0) {
    h.write_attribute(g, "radius", p.radius);
    h.write_attribute(g, "layer", p.layer);
  }
  if (p.fit_radius > 0) {
    h.write_attribute(g, "fit_radius", p.fit_radius);
    h.write_attribute(g, "fit", p.fit);
  }
}

/// frame_<k>.h5, six digits: the folder lists in frame order.
std::filesystem::path spool_frame(const std::filesystem::path& folder, std::size_t k) {
  std::string n = std::to_string(k);
  if (n.size() < 6) n.insert(0, 6 - n.size(), '0');
  return folder / ("frame_" + n + ".h5");
}

/// Index of a spooled frame file name, or -1 for anything else (temporary files of a killed write).
long spool_index(const std::filesystem::path& file) {
  const std::string n = file.filename().string();
  if (n.size() != 15 || n.rfind("frame_", 0) != 0 || n.substr(12) != ".h5") return -1;
  for (std::size_t c = 6; c < 12; ++c)
    if (n[c] < '0' || n[c] > '9') return -1;
  return std::stol(n.substr(6, 6));
}

/// The temporary file of a frame write that was killed: "frame_NNNNNN.h5.tmp.PID.N".
bool is_frame_temporary(const std::filesystem::path& file) {
  const std::string n = file.filename().string();
  return n.size() > 20 && spool_index(n.substr(0, 15)) >= 0 && n.compare(15, 5, ".tmp.") == 0;
}

/// A frame file that simulate wrote: HDF5 with the root attribute spool_frame (a file of the
/// user's that only looks like one by its name stays).
bool is_spool_frame_file(const std::filesystem::path& file) {
  try {
    const h5::File h = h5::File::open_read(file);
    return h.has_attribute("/", "spool_frame");
  } catch (const std::exception&) {
    return false;
  }
}

/// Removes the frame files of a spool folder, then the folder if that left it empty.
void remove_spool(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file(ec) && (spool_index(e.path()) >= 0 || is_frame_temporary(e.path()))) std::filesystem::remove(e.path(), ec);
  std::filesystem::remove(folder, ec);  // only when empty
}

}  // namespace

void ResultsWriter::check_spool(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  const fs::path folder = spool_folder(target);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(folder, ec))) return;
  if (!fs::is_directory(fs::symlink_status(folder, ec)))
    throw InputError(folder.string() + ": the frame spool folder of " + target.string() +
                     " exists and is not a folder; simulate replaces only its own spool: move it away or give -o another path");
  std::vector<fs::path> foreign;
  for (const auto& e : fs::directory_iterator(folder))
    if (!e.is_regular_file() || e.is_symlink() || !(is_frame_temporary(e.path()) || (spool_index(e.path()) >= 0 && is_spool_frame_file(e.path()))))
      foreign.push_back(e.path());
  if (foreign.empty()) return;
  std::sort(foreign.begin(), foreign.end());
  throw InputError(folder.string() + ": the frame spool folder of " + target.string() + " holds " +
                   foreign.front().filename().string() +
                   ", which is not a frame file of simulate (frame_NNNNNN.h5); simulate removes only its own frames: "
                   "move the file away or give -o another path");
}

struct ResultsWriter::Impl {
  std::filesystem::path target;
  ResultsParticles particles;  // spool: each frame file repeats them (a complete results file)
  double thickness = 1;
  std::map<std::string, std::string> attributes;
  std::vector<ResultsEffect> effects;
  std::filesystem::path spool;  // empty: frames go straight into the temporary target
  std::unique_ptr<AtomicOutput> out;
  std::unique_ptr<h5::File> file;
  std::vector<ProbeSeries> probes;  // spool: written at commit, after the frames
  std::vector<FieldSpec> specs = core_field_specs();  // one per dataset: the core and the declared
  bool committed = false;
  /// spool: the frame file in writing on a second thread (compression and fsync overlap the
  /// next increments); the only HDF5 calls in flight while it runs.
  std::future<void> pending;
  void wait() {
    if (pending.valid()) pending.get();  // rethrows the writer's error
  }
};

std::filesystem::path ResultsWriter::spool_folder(const std::filesystem::path& target) {
  std::filesystem::path f = target;
  f += ".frames";
  return f;
}

ResultsWriter::ResultsWriter(const std::filesystem::path& target, const ResultsParticles& p, double thickness,
                             const std::map<std::string, std::string>& attributes, const ResultsSpool& spool,
                             const std::vector<ResultsEffect>& effects) {
  const std::size_t n = p.x.size();
  if (p.y.size() != n || p.radius.size() != n || p.layer.size() != n)
    throw InputError(target.string() + ": particle arrays x, y, radius, layer differ in length");
  impl_ = std::make_unique<Impl>();
  impl_->target = target;
  impl_->thickness = thickness;
  impl_->attributes = attributes;
  impl_->effects = effects;
  particles_ = n;
  if (!spool.enabled) {
    impl_->out = std::make_unique<AtomicOutput>(target);
    impl_->file = std::make_unique<h5::File>(h5::File::create(impl_->out->temp_path()));
    write_header(*impl_->file, p, thickness, attributes, effects);
    return;
  }
  namespace fs = std::filesystem;
  impl_->particles = p;
  impl_->spool = spool_folder(target);
  check_output_path(target, "results");
  check_spool(target);  // before anything in it is removed
  if (!spool.resume && fs::exists(impl_->spool))
    log_info("removing the frames of an earlier run left in " + impl_->spool.string());
  fs::create_directories(impl_->spool);
  // Resume: frames 0..resume_frames-1 must be there, complete; later ones (written after the
  // checkpoint) and temporary files of an interrupted write are removed.
  const std::size_t keep = spool.resume ? spool.resume_frames : 0;
  for (std::size_t k = 0; k < keep; ++k) {
    const fs::path f = spool_frame(impl_->spool, k);
    if (!fs::exists(f))
      throw IoError(f.string() + ": frame " + std::to_string(k) + " of the interrupted run is missing; cannot resume " + target.string());
    const ResultsFile check(f);
    if (check.frames() != 1 || check.particles().size() != n)
      throw IoError(f.string() + ": not a frame of this run (" + std::to_string(check.particles().size()) + " particles)");
  }
  for (const auto& e : fs::directory_iterator(impl_->spool)) {
    const long k = spool_index(e.path());
    if (k < 0 || std::size_t(k) >= keep) fs::remove(e.path());
  }
  frames_ = keep;
}

ResultsWriter::~ResultsWriter() {
  if (impl_ && impl_->pending.valid()) {
    try {
      impl_->pending.get();
    } catch (...) {  // the run is failing already; the frame's temporary file is removed by its writer
    }
  }
  if (!impl_ || impl_->committed || impl_->spool.empty()) return;
  std::error_code ec;  // a spool without frames is of no use: nothing is left behind
  if (frames_ == 0 && std::filesystem::is_empty(impl_->spool, ec)) std::filesystem::remove(impl_->spool, ec);
}

void ResultsWriter::declare_fields(const std::vector<FieldSpec>& specs) {
  impl_->wait();  // a frame in writing reads the specs
  const std::string& t = impl_->target.string();
  for (const FieldSpec& s : expand_components(specs)) {
    if (s.name.empty() || s.name == "layer" || s.name == "bonds" || s.name.find('/') != std::string::npos)
      throw InputError(t + ": bad field name '" + s.name + "'");
    if (find_spec(impl_->specs, s.name, s.site))
      throw InputError(t + ": field '" + s.name + "' is declared twice" +
                       (find_spec(core_field_specs(), s.name, s.site) ? " (a core field of the lattice)" : ""));
    impl_->specs.push_back(s);
  }
}

void ResultsWriter::write_frame(const FrameInfo& info, const std::map<std::string, std::vector<double>>& fields,
                                const std::vector<std::uint8_t>& layer,
                                const std::map<std::string, std::vector<double>>& bond_fields) {
  const std::string& t = impl_->target.string();
  for (const auto& s : core_field_specs())
    if (s.required && !fields.count(s.name))
      throw InputError(t + ": frame " + std::to_string(frames_) + ": missing required field '" + s.name + "'");
  for (const auto& [name, v] : fields) {
    if (name == "layer" || name.empty() || name.find('/') != std::string::npos) throw InputError(t + ": bad field name '" + name + "'");
    if (!find_spec(impl_->specs, name, FieldSpec::Site::kParticle))
      throw InputError(t + ": frame " + std::to_string(frames_) + ": field '" + name +
                       "' is not declared (a field is written with its unit: Effect::output_fields, ResultsWriter::declare_fields)");
    if (v.size() != particles_)
      throw InputError(t + ": frame " + std::to_string(frames_) + " field '" + name + "' has " + std::to_string(v.size()) +
                       " values, expected " + std::to_string(particles_));
  }
  if (!layer.empty() && layer.size() != particles_)
    throw InputError(t + ": frame " + std::to_string(frames_) + ": layer needs one label per particle");
  std::size_t m = 0;
  for (const auto& [name, v] : bond_fields) {
    if (name.empty() || name.find('/') != std::string::npos) throw InputError(t + ": bad bond field name '" + name + "'");
    if (!find_spec(impl_->specs, name, FieldSpec::Site::kBond))
      throw InputError(t + ": frame " + std::to_string(frames_) + ": bond field '" + name +
                       "' is not declared (a field is written with its unit: Effect::output_fields, ResultsWriter::declare_fields)");
    if (m && v.size() != m) throw InputError(t + ": bond field '" + name + "' differs in length from the others");
    m = v.size();
  }
  if (impl_->spool.empty()) {
    write_frame_group(*impl_->file, frame_group(frames_), info, fields, layer, bond_fields, impl_->specs);
  } else {  // a complete one-frame results file, published atomically, written on a second thread
    impl_->wait();  // one frame in flight at most
    impl_->pending = std::async(std::launch::async, [im = impl_.get(), k = frames_, info, fields, layer, bond_fields] {
      write_file_atomic(spool_frame(im->spool, k), [&](const std::filesystem::path& tmp) {
        h5::File h = h5::File::create(tmp);
        write_header(h, im->particles, im->thickness, im->attributes, im->effects);
        h.write_attribute("/", "spool_frame", std::int64_t(k));
        write_frame_group(h, frame_group(0), info, fields, layer, bond_fields, im->specs);
        h.write_attribute("/", "frames", std::int64_t(1));
        h.close();
      });
    });
  }
  ++frames_;
}

void ResultsWriter::flush() { impl_->wait(); }

void ResultsWriter::write_probe(const ProbeSeries& p) {
  const std::string& t = impl_->target.string();
  if (p.name.empty() || p.name.find('/') != std::string::npos) throw InputError(t + ": bad probe name '" + p.name + "'");
  if (!p.series.count("time")) throw InputError(t + ": probe '" + p.name + "' needs a time series");
  if (!(p.radius >= 0) || !std::isfinite(p.radius)) throw InputError(t + ": probe '" + p.name + "': radius must be >= 0");
  for (const auto& [s, v] : p.series)
    if (v.size() != frames_)
      throw InputError(t + ": probe '" + p.name + "' series '" + s + "' has " + std::to_string(v.size()) +
                       " values, expected one per frame (" + std::to_string(frames_) + ")");
  if (impl_->spool.empty()) write_probe_group(*impl_->file, p);
  else impl_->probes.push_back(p);
}

void ResultsWriter::commit() {
  if (impl_->committed) return;
  impl_->wait();
  if (!impl_->spool.empty()) {  // gather the spooled frames into the target
    impl_->out = std::make_unique<AtomicOutput>(impl_->target);
    impl_->file = std::make_unique<h5::File>(h5::File::create(impl_->out->temp_path()));
    write_header(*impl_->file, impl_->particles, impl_->thickness, impl_->attributes, impl_->effects);
    for (std::size_t k = 0; k < frames_; ++k) {
      const h5::File src = h5::File::open_read(spool_frame(impl_->spool, k));
      impl_->file->copy_from(src, frame_group(0), frame_group(k));
    }
    for (const auto& p : impl_->probes) write_probe_group(*impl_->file, p);
  }
  impl_->file->write_attribute("/", "frames", std::int64_t(frames_));
  impl_->file->close();
  impl_->out->commit();
  impl_->committed = true;
  if (!impl_->spool.empty()) {  // once the results are published (with the run's other outputs)
    OutputPlan::after_commit([folder = impl_->spool] { remove_spool(folder); });
  }
}

}  // namespace tbc
