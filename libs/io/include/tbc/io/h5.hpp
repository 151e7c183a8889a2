// A thin RAII layer over the HDF5 C API, used by every HDF5 schema of the project.
// Object time tracking is switched off so that the same content gives a bit-identical file.
// Errors become tbc::IoError naming the file and the dataset or attribute.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tbc::h5 {

/// An open HDF5 file. Paths inside are "/group/name"; groups are created as needed on write.
class File {
 public:
  /// Creates (truncates) `path` for writing.
  static File create(const std::filesystem::path& path);
  /// Opens `path` read-only; IoError if missing or not HDF5.
  static File open_read(const std::filesystem::path& path);
  ~File();
  File(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  const std::string& name() const { return name_; }
  bool has(const std::string& object_path) const;
  bool has_attribute(const std::string& object_path, const std::string& attr) const;

  template <class T> void write(const std::string& dataset, const std::vector<T>& values);
  template <class T> std::vector<T> read(const std::string& dataset) const;
  /// Number of elements of a 1-D dataset.
  std::size_t length(const std::string& dataset) const;

  void write_attribute(const std::string& object_path, const std::string& attr, double value);
  void write_attribute(const std::string& object_path, const std::string& attr, std::int64_t value);
  void write_attribute(const std::string& object_path, const std::string& attr, const std::string& value);
  double read_double(const std::string& object_path, const std::string& attr) const;
  std::int64_t read_int(const std::string& object_path, const std::string& attr) const;
  std::string read_string(const std::string& object_path, const std::string& attr) const;

  /// Creates the group (and its parents) if missing.
  void ensure_group(const std::string& group_path);
  /// Names of the links (datasets and groups) in a group, sorted; empty if the group is absent.
  std::vector<std::string> members(const std::string& group_path) const;
  /// Names of the attributes of an object, sorted; empty if the object is absent.
  std::vector<std::string> attributes(const std::string& object_path) const;
  /// Copies the object `src_path` of `src` (a group with everything in it, or a dataset) to
  /// `dst_path` here (parents created), data and attributes unchanged (H5Ocopy).
  void copy_from(const File& src, const std::string& src_path, const std::string& dst_path);
  /// Closes the file, flushing everything; IoError on failure.
  void close();

 private:
  File(hid_t id, std::string name) : id_(id), name_(std::move(name)) {}
  hid_t open_object(const std::string& object_path) const;
  void write_raw(const std::string& dataset, hid_t type, std::size_t n, const void* data);
  void read_raw(const std::string& dataset, hid_t type, std::size_t n, void* data) const;
  void write_attribute_raw(const std::string& object_path, const std::string& attr, hid_t type, const void* data);
  hid_t id_ = -1;
  std::string name_;
};

}  // namespace tbc::h5
