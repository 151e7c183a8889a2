// HDF5 C API wrapper: datasets are 1-D, attributes scalar. Time tracking off for reproducibility.
#include "tbc/io/h5.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "tbc/core/errors.hpp"

namespace tbc::h5 {
namespace {

template <class T> hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else static_assert(sizeof(T) == 0, "unsupported HDF5 element type");
}

/// Silences HDF5's own error stack printing; we report errors ourselves.
struct QuietErrors {
  QuietErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const QuietErrors kQuiet;

struct Handle {  // closes any HDF5 id with the right function
  hid_t id;
  herr_t (*closer)(hid_t);
  ~Handle() {
    if (id >= 0) closer(id);
  }
};

std::string parent_of(const std::string& p) {
  auto pos = p.find_last_of('/');
  return pos == 0 || pos == std::string::npos ? "/" : p.substr(0, pos);
}
}  // namespace

File File::create(const std::filesystem::path& path) {
  Handle fcpl{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id, H5P_DEFAULT);
  if (id < 0) throw IoError(path.string() + ": cannot create HDF5 file");
  return File(id, path.string());
}

File File::open_read(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw IoError(path.string() + ": file does not exist");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw IoError(path.string() + ": not an HDF5 file");
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw IoError(path.string() + ": cannot open HDF5 file (truncated or corrupt?)");
  return File(id, path.string());
}

File::File(File&& other) noexcept : id_(other.id_), name_(std::move(other.name_)) { other.id_ = -1; }

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}

void File::close() {
  if (id_ < 0) return;
  herr_t rc = H5Fclose(id_);
  id_ = -1;
  if (rc < 0) throw IoError(name_ + ": error closing HDF5 file");
}

bool File::has(const std::string& object_path) const {
  // Walk the path so that a missing parent is not an error.
  std::size_t pos = 1;
  while (true) {
    auto next = object_path.find('/', pos);
    std::string prefix = object_path.substr(0, next);
    if (H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

bool File::has_attribute(const std::string& object_path, const std::string& attr) const {
  if (!has(object_path) && object_path != "/") return false;
  return H5Aexists_by_name(id_, object_path.c_str(), attr.c_str(), H5P_DEFAULT) > 0;
}

void File::ensure_group(const std::string& group_path) {
  if (group_path == "/" || has(group_path)) return;
  ensure_group(parent_of(group_path));
  Handle gcpl{H5Pcreate(H5P_GROUP_CREATE), H5Pclose};
  H5Pset_obj_track_times(gcpl.id, false);
  Handle g{H5Gcreate2(id_, group_path.c_str(), H5P_DEFAULT, gcpl.id, H5P_DEFAULT), H5Gclose};
  if (g.id < 0) throw IoError(name_ + ": cannot create group " + group_path);
}

std::vector<std::string> File::members(const std::string& group_path) const {
  std::vector<std::string> names;
  if (group_path != "/" && !has(group_path)) return names;
  Handle g{H5Gopen2(id_, group_path.c_str(), H5P_DEFAULT), H5Gclose};
  if (g.id < 0) return names;
  auto cb = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  H5Literate(g.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &names);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> File::attributes(const std::string& object_path) const {
  std::vector<std::string> names;
  if (object_path != "/" && !has(object_path)) return names;
  Handle o{H5Oopen(id_, object_path.c_str(), H5P_DEFAULT), H5Oclose};
  if (o.id < 0) return names;
  auto cb = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  H5Aiterate2(o.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &names);
  std::sort(names.begin(), names.end());
  return names;
}

void File::copy_from(const File& src, const std::string& src_path, const std::string& dst_path) {
  if (!src.has(src_path)) throw IoError(src.name_ + ": missing object " + src_path);
  ensure_group(parent_of(dst_path));
  if (H5Ocopy(src.id_, src_path.c_str(), id_, dst_path.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    throw IoError(name_ + ": cannot copy " + src.name_ + ":" + src_path + " to " + dst_path);
}

hid_t File::open_object(const std::string& object_path) const {
  hid_t obj = H5Oopen(id_, object_path.c_str(), H5P_DEFAULT);
  if (obj < 0) throw IoError(name_ + ": missing object " + object_path);
  return obj;
}

void File::write_raw(const std::string& dataset, hid_t type, std::size_t n, const void* data) {
  ensure_group(parent_of(dataset));
  hsize_t dims[1] = {static_cast<hsize_t>(n)};
  Handle space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  Handle dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  H5Pset_obj_track_times(dcpl.id, false);
  if (n > 0) {  // chunked + deflate: packings of a million discs stay small on disk
    hsize_t chunk[1] = {std::min<hsize_t>(n, 65536)};
    H5Pset_chunk(dcpl.id, 1, chunk);
    H5Pset_shuffle(dcpl.id);
    H5Pset_deflate(dcpl.id, 4);
  }
  Handle ds{H5Dcreate2(id_, dataset.c_str(), type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw IoError(name_ + ": cannot create dataset " + dataset);
  if (n > 0 && H5Dwrite(ds.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw IoError(name_ + ": cannot write dataset " + dataset);
}

std::size_t File::length(const std::string& dataset) const {
  if (!has(dataset)) throw IoError(name_ + ": missing dataset " + dataset);
  Handle ds{H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw IoError(name_ + ": " + dataset + " is not a dataset");
  Handle space{H5Dget_space(ds.id), H5Sclose};
  if (H5Sget_simple_extent_ndims(space.id) != 1) throw IoError(name_ + ": dataset " + dataset + " is not one-dimensional");
  hsize_t dims[1];
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  // The length must fit the bytes the dataset stores (deflate packs at most about 1,032:1) and the
  // file: a corrupt dataspace claiming 10^18 elements is refused here, before anything is
  // allocated for it (found by tests/fuzz/fuzz_results_reader).
  Handle ftype{H5Dget_type(ds.id), H5Tclose};
  const double esize = ftype.id < 0 ? 0.0 : double(H5Tget_size(ftype.id));
  hsize_t file_size = 0;
  H5Fget_filesize(id_, &file_size);
  const double stored = std::min(double(H5Dget_storage_size(ds.id)), double(file_size));
  if (dims[0] > 0 && double(dims[0]) * std::max(esize, 1.0) > 1100.0 * stored + 1048576.0)
    throw IoError(name_ + ": dataset " + dataset + " claims " + std::to_string(dims[0]) + " elements of " + std::to_string(std::llround(esize)) +
                  " bytes but stores " + std::to_string(std::llround(stored)) + " bytes (truncated or corrupt file?)");
  return static_cast<std::size_t>(dims[0]);
}

void File::read_raw(const std::string& dataset, hid_t type, std::size_t n, void* data) const {
  if (n == 0) return;
  Handle ds{H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw IoError(name_ + ": cannot read dataset " + dataset + " (truncated or corrupt file?)");
  // What HDF5 1.10.8 would otherwise read past its own buffers on a crafted file (found by
  // tests/fuzz/fuzz_results_reader): a numeric file type of more than 8 bytes (a 65,544-byte
  // float converted to double overflows the conversion buffer), and data stored in the object
  // header (compact layout, whose size HDF5 does not check against the dataspace). The project
  // writes chunked datasets of 1-8-byte numbers only; contiguous ones (other writers) must store
  // at least n elements.
  Handle ftype{H5Dget_type(ds.id), H5Tclose};
  const H5T_class_t cls = ftype.id < 0 ? H5T_NO_CLASS : H5Tget_class(ftype.id);
  const std::size_t esize = ftype.id < 0 ? 0 : H5Tget_size(ftype.id);
  if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || esize == 0 || esize > 8)
    throw IoError(name_ + ": dataset " + dataset + " has an unexpected element type (expected integers or floats of 1-8 bytes, found " +
                  std::to_string(esize) + " bytes; corrupt file?)");
  Handle dcpl{H5Dget_create_plist(ds.id), H5Pclose};
  const H5D_layout_t layout = dcpl.id < 0 ? H5D_LAYOUT_ERROR : H5Pget_layout(dcpl.id);
  if (layout != H5D_CHUNKED && layout != H5D_CONTIGUOUS)
    throw IoError(name_ + ": dataset " + dataset + " has an unexpected storage layout (expected chunked or contiguous; corrupt file?)");
  if (layout == H5D_CONTIGUOUS && H5Dget_storage_size(ds.id) / esize < n)
    throw IoError(name_ + ": dataset " + dataset + " stores fewer bytes than its " + std::to_string(n) + " elements need (truncated or corrupt file?)");
  if (H5Dread(ds.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw IoError(name_ + ": cannot read dataset " + dataset + " (truncated or corrupt file?)");
}

template <class T> void File::write(const std::string& dataset, const std::vector<T>& values) {
  write_raw(dataset, native_type<T>(), values.size(), values.data());
}

template <class T> std::vector<T> File::read(const std::string& dataset) const {
  std::vector<T> v(length(dataset));
  read_raw(dataset, native_type<T>(), v.size(), v.data());
  return v;
}

#define TBC_H5_INSTANTIATE(T)                                                   \
  template void File::write<T>(const std::string&, const std::vector<T>&); \
  template std::vector<T> File::read<T>(const std::string&) const;
TBC_H5_INSTANTIATE(double)
TBC_H5_INSTANTIATE(float)
TBC_H5_INSTANTIATE(std::int32_t)
TBC_H5_INSTANTIATE(std::int64_t)
TBC_H5_INSTANTIATE(std::uint8_t)
#undef TBC_H5_INSTANTIATE

void File::write_attribute_raw(const std::string& object_path, const std::string& attr, hid_t type, const void* data) {
  ensure_group(object_path);
  Handle obj{open_object(object_path), H5Oclose};
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  if (H5Aexists(obj.id, attr.c_str()) > 0) H5Adelete(obj.id, attr.c_str());
  Handle a{H5Acreate2(obj.id, attr.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Awrite(a.id, type, data) < 0)
    throw IoError(name_ + ": cannot write attribute " + object_path + "@" + attr);
}

void File::write_attribute(const std::string& object_path, const std::string& attr, double value) {
  write_attribute_raw(object_path, attr, H5T_NATIVE_DOUBLE, &value);
}
void File::write_attribute(const std::string& object_path, const std::string& attr, std::int64_t value) {
  write_attribute_raw(object_path, attr, H5T_NATIVE_INT64, &value);
}
void File::write_attribute(const std::string& object_path, const std::string& attr, const std::string& value) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, std::max<std::size_t>(value.size(), 1));
  H5Tset_strpad(type.id, H5T_STR_NULLPAD);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_attribute_raw(object_path, attr, type.id, padded.data());
}

namespace {
Handle open_attr(hid_t file, const std::string& fname, const std::string& object_path, const std::string& attr) {
  hid_t a = H5Aopen_by_name(file, object_path.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw IoError(fname + ": missing attribute " + object_path + "@" + attr);
  // Every attribute of the schemas is one value: an array (or an empty one) would be read past
  // the single value's buffer.
  const hid_t space = H5Aget_space(a);
  const hssize_t points = space < 0 ? -1 : H5Sget_simple_extent_npoints(space);
  if (space >= 0) H5Sclose(space);
  if (points != 1) {
    H5Aclose(a);
    throw IoError(fname + ": attribute " + object_path + "@" + attr + " must hold a single value");
  }
  return Handle{a, H5Aclose};
}
}  // namespace

double File::read_double(const std::string& object_path, const std::string& attr) const {
  Handle a = open_attr(id_, name_, object_path, attr);
  double v = 0;
  if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) throw IoError(name_ + ": attribute " + object_path + "@" + attr + " is not a number");
  return v;
}

std::int64_t File::read_int(const std::string& object_path, const std::string& attr) const {
  Handle a = open_attr(id_, name_, object_path, attr);
  std::int64_t v = 0;
  if (H5Aread(a.id, H5T_NATIVE_INT64, &v) < 0) throw IoError(name_ + ": attribute " + object_path + "@" + attr + " is not an integer");
  return v;
}

std::string File::read_string(const std::string& object_path, const std::string& attr) const {
  Handle a = open_attr(id_, name_, object_path, attr);
  Handle type{H5Aget_type(a.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING) throw IoError(name_ + ": attribute " + object_path + "@" + attr + " is not a string");
  if (H5Tis_variable_str(type.id) > 0) throw IoError(name_ + ": attribute " + object_path + "@" + attr + ": variable-length strings are not supported");
  std::size_t n = H5Tget_size(type.id);
  std::string s(n, '\0');
  if (H5Aread(a.id, type.id, s.data()) < 0) throw IoError(name_ + ": cannot read attribute " + object_path + "@" + attr);
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

}  // namespace tbc::h5
