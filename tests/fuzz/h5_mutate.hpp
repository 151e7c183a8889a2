// Structure-aware mutations of a valid HDF5 file, for the content fuzzers (fuzz_*_content.cpp).
//
// The byte-level fuzzers of the HDF5 readers find use-after-free bugs inside Debian 12's HDF5
// 1.10.8 itself within seconds (tests/fuzz/CMakeLists.txt), so they cannot run in CI. These
// mutations go through the HDF5 API instead: every file they make is a well-formed HDF5 file whose
// *content* is wrong (objects deleted, datasets of another type, length, rank or value, attributes
// replaced, objects added under known names), which is what this project's readers must validate.
#pragma once
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace tbc_fuzz {

/// The bytes of a file (the template every input starts from).
inline std::vector<char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

struct H5Objects {
  std::vector<std::string> groups{"/"};
  std::vector<std::string> datasets;
  std::vector<std::pair<std::string, std::string>> attributes;  // (object, attribute)
};

inline herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* data) {
  auto* out = static_cast<std::pair<std::vector<std::pair<std::string, std::string>>*, std::string>*>(data);
  out->first->emplace_back(out->second, name);
  return 0;
}

inline herr_t collect_object(hid_t root, const char* name, const H5O_info_t* info, void* data) {
  auto* objs = static_cast<H5Objects*>(data);
  const std::string path = std::string(name) == "." ? "/" : "/" + std::string(name);
  if (info->type == H5O_TYPE_GROUP && path != "/") objs->groups.push_back(path);
  if (info->type == H5O_TYPE_DATASET) objs->datasets.push_back(path);
  std::pair<std::vector<std::pair<std::string, std::string>>*, std::string> ctx{&objs->attributes, path};
  H5Aiterate_by_name(root, path.c_str(), H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect_attribute, &ctx, H5P_DEFAULT);
  return 0;
}

inline H5Objects list_objects(hid_t file) {
  H5Objects objs;
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect_object, &objs);
  return objs;
}

/// Names the readers look for, so that added objects hit the schema and not only unknown names.
inline const std::vector<std::string>& known_names() {
  static const std::vector<std::string> names{
      "x", "y", "radius", "layer", "frames", "time", "load_factor", "temperature", "ux", "uy", "theta",
      "sxx", "syy", "sxy", "szz", "von_mises", "creep_exx", "creep_eq", "bonds", "i", "j", "count",
      "format", "version", "tool", "thickness", "probes", "particle", "fit_radius", "fit", "effects",
      "particles", "mask", "pixel_size", "labels", "bond_axial_force", "0", "1", "2", "4294967296"};
  return names;
}

/// One dataspace: scalar, or 1-D / 2-D with small extents (zero allowed).
inline hid_t fuzzed_space(FuzzedDataProvider& fdp, std::size_t& count) {
  switch (fdp.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      count = 1;
      return H5Screate(H5S_SCALAR);
    case 1: {
      hsize_t n[2] = {fdp.ConsumeIntegralInRange<hsize_t>(0, 3), fdp.ConsumeIntegralInRange<hsize_t>(0, 5)};
      count = std::size_t(n[0] * n[1]);
      return H5Screate_simple(2, n, nullptr);
    }
    default: {
      hsize_t n = fdp.ConsumeIntegralInRange<hsize_t>(0, 64);
      count = std::size_t(n);
      return H5Screate_simple(1, &n, nullptr);
    }
  }
}

/// A value of one of the types the schema uses (or does not): fills `bytes` for `count` elements.
inline hid_t fuzzed_type(FuzzedDataProvider& fdp, std::size_t count, std::vector<unsigned char>& bytes,
                         std::vector<std::string>& strings, std::vector<const char*>& string_ptrs) {
  static const hid_t numeric[] = {H5T_NATIVE_DOUBLE, H5T_NATIVE_FLOAT, H5T_NATIVE_INT64, H5T_NATIVE_INT32,
                                  H5T_NATIVE_UINT8, H5T_NATIVE_INT8, H5T_NATIVE_UINT64};
  const int pick = fdp.ConsumeIntegralInRange<int>(0, 8);
  if (pick < 7) {
    const hid_t type = numeric[pick];
    const std::size_t size = H5Tget_size(type);
    bytes.assign(count * size, 0);
    if (type == H5T_NATIVE_DOUBLE && fdp.ConsumeBool()) {  // special values more often than chance
      static const double special[] = {0.0, -1.0, 1e300, -1e-300, std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::infinity(), 4294967296.0, 1.5};
      for (std::size_t k = 0; k < count; ++k) {
        const double v = special[fdp.ConsumeIntegralInRange<int>(0, 7)];
        std::memcpy(bytes.data() + k * size, &v, size);
      }
    } else {
      const auto raw = fdp.ConsumeBytes<unsigned char>(bytes.size());
      std::copy(raw.begin(), raw.end(), bytes.begin());
    }
    return H5Tcopy(type);
  }
  strings.clear();
  string_ptrs.clear();
  for (std::size_t k = 0; k < count; ++k) strings.push_back(fdp.ConsumeRandomLengthString(24));
  for (const auto& s : strings) string_ptrs.push_back(s.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  if (pick == 7) {
    H5Tset_size(type, H5T_VARIABLE);
    bytes.resize(count * sizeof(const char*));
    if (!bytes.empty()) std::memcpy(bytes.data(), string_ptrs.data(), bytes.size());
  } else {
    const std::size_t width = fdp.ConsumeIntegralInRange<std::size_t>(1, 16);
    H5Tset_size(type, width);
    bytes.assign(count * width, 0);
    for (std::size_t k = 0; k < count; ++k) std::memcpy(bytes.data() + k * width, strings[k].data(), std::min(width, strings[k].size()));
  }
  return type;
}

/// A fuzzed value: its dataspace, its type and the bytes of its elements (strings it points to
/// kept alive beside them). Closes its HDF5 ids.
struct FuzzedValue {
  std::size_t count = 0;
  hid_t space = -1, type = -1;
  std::vector<unsigned char> bytes;
  std::vector<std::string> strings;
  std::vector<const char*> ptrs;
  explicit FuzzedValue(FuzzedDataProvider& fdp) {
    space = fuzzed_space(fdp, count);
    type = fuzzed_type(fdp, count, bytes, strings, ptrs);
  }
  FuzzedValue(const FuzzedValue&) = delete;
  FuzzedValue& operator=(const FuzzedValue&) = delete;
  ~FuzzedValue() {
    H5Tclose(type);
    H5Sclose(space);
  }
};

inline void write_dataset(hid_t file, const std::string& path, FuzzedDataProvider& fdp) {
  const FuzzedValue v(fdp);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t ds = H5Dcreate2(file, path.c_str(), v.type, v.space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (ds >= 0) {
    if (v.count > 0) H5Dwrite(ds, v.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.bytes.data());
    H5Dclose(ds);
  }
  H5Pclose(lcpl);
}

inline void write_attribute(hid_t file, const std::string& object, const std::string& name, FuzzedDataProvider& fdp) {
  const FuzzedValue v(fdp);
  const hid_t attr = H5Acreate_by_name(file, object.c_str(), name.c_str(), v.type, v.space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    if (v.count > 0) H5Awrite(attr, v.type, v.bytes.data());
    H5Aclose(attr);
  }
}

/// The templates named by the environment variable TBC_FUZZ_TEMPLATE (':'-separated valid files
/// of the fuzzer's kind); aborts, naming `fuzzer`, when it names none.
inline std::vector<std::vector<char>> templates_from_environment(const char* fuzzer) {
  std::vector<std::vector<char>> files;
  const char* names = std::getenv("TBC_FUZZ_TEMPLATE");
  const std::string list = names ? names : "";
  for (std::size_t a = 0; a <= list.size();) {
    const std::size_t b = std::min(list.find(':', a), list.size());
    const std::string name = list.substr(a, b - a);
    if (!name.empty() && std::filesystem::is_regular_file(name)) files.push_back(read_bytes(name));
    a = b + 1;
  }
  if (files.empty()) {
    std::fprintf(stderr, "%s: TBC_FUZZ_TEMPLATE must name valid files (separated by ':')\n", fuzzer);
    std::abort();
  }
  return files;
}

template <class T>
const T& pick(FuzzedDataProvider& fdp, const std::vector<T>& v) {
  return v[fdp.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)];
}

/// Applies one to eight content mutations to the HDF5 file at `path` (opened read-write).
inline void mutate(const std::filesystem::path& path, FuzzedDataProvider& fdp) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return;
  const int mutations = fdp.ConsumeIntegralInRange<int>(1, 8);
  for (int m = 0; m < mutations && fdp.remaining_bytes() > 0; ++m) {
    const H5Objects objs = list_objects(file);
    switch (fdp.ConsumeIntegralInRange<int>(0, 5)) {
      case 0:  // delete a dataset or a group
        if (fdp.ConsumeBool() && !objs.datasets.empty()) H5Ldelete(file, pick(fdp, objs.datasets).c_str(), H5P_DEFAULT);
        else if (objs.groups.size() > 1) H5Ldelete(file, objs.groups[fdp.ConsumeIntegralInRange<std::size_t>(1, objs.groups.size() - 1)].c_str(), H5P_DEFAULT);
        break;
      case 1:  // delete an attribute
        if (!objs.attributes.empty()) {
          const auto& a = pick(fdp, objs.attributes);
          H5Adelete_by_name(file, a.first.c_str(), a.second.c_str(), H5P_DEFAULT);
        }
        break;
      case 2:  // replace a dataset by one of another type, shape or value
        if (!objs.datasets.empty()) {
          const std::string d = pick(fdp, objs.datasets);
          H5Ldelete(file, d.c_str(), H5P_DEFAULT);
          write_dataset(file, d, fdp);
        }
        break;
      case 3:  // replace an attribute
        if (!objs.attributes.empty()) {
          const auto a = pick(fdp, objs.attributes);
          H5Adelete_by_name(file, a.first.c_str(), a.second.c_str(), H5P_DEFAULT);
          write_attribute(file, a.first, a.second, fdp);
        }
        break;
      case 4: {  // add a dataset under a known or fuzzed name
        const std::string name = fdp.ConsumeBool() ? pick(fdp, known_names()) : fdp.ConsumeRandomLengthString(12);
        if (name.empty() || name.find('/') != std::string::npos || name == "." ) break;
        const std::string& group = pick(fdp, objs.groups);
        write_dataset(file, (group == "/" ? "" : group) + "/" + name, fdp);
        break;
      }
      default: {  // add an attribute under a known or fuzzed name
        const std::string name = fdp.ConsumeBool() ? pick(fdp, known_names()) : fdp.ConsumeRandomLengthString(12);
        if (name.empty()) break;
        const std::string& object = fdp.ConsumeBool() || objs.datasets.empty() ? pick(fdp, objs.groups) : pick(fdp, objs.datasets);
        write_attribute(file, object, name, fdp);
        break;
      }
    }
  }
  H5Fclose(file);
}

/// Writes one of `templates` (chosen by the input) to `path`, then mutates it.
inline void mutate_template(const std::filesystem::path& path, const std::vector<std::vector<char>>& templates, FuzzedDataProvider& fdp) {
  write_bytes(path, templates[fdp.ConsumeIntegralInRange<std::size_t>(0, templates.size() - 1)]);
  mutate(path, fdp);
}

}  // namespace tbc_fuzz
