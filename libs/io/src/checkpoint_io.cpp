// Checkpoint file reader and writer (docs/formats.md, "Checkpoint file").
#include "tbc/io/checkpoint_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/io/h5.hpp"

namespace tbc {
namespace fs = std::filesystem;
namespace {

std::string dataset_name(std::string key) {
  if (key.empty() || key.find(':') != std::string::npos)
    throw InputError("checkpoint key '" + key + "': expected a non-empty key without ':'");
  std::replace(key.begin(), key.end(), '/', ':');
  return key;
}

std::string key_of(std::string name) {
  std::replace(name.begin(), name.end(), ':', '/');
  return name;
}

void fsync_folder(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // best effort: the data themselves are already on disk
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_checkpoint(const fs::path& path, const Archive& archive, const fs::path& previous) {
  AtomicOutput out(path);
  {
    h5::File h = h5::File::create(out.temp_path());
    h.write_attribute("/", "format", std::string(kCheckpointFormat));
    h.write_attribute("/", "format_version", kCheckpointFormatVersion);
    h.ensure_group("/real");
    h.ensure_group("/int");
    h.ensure_group("/text");
    for (const auto& [k, v] : archive.all_reals()) h.write("/real/" + dataset_name(k), v);
    for (const auto& [k, v] : archive.all_ints()) h.write("/int/" + dataset_name(k), v);
    for (const auto& [k, v] : archive.all_texts())
      h.write("/text/" + dataset_name(k), std::vector<std::uint8_t>(v.begin(), v.end()));
    h.close();
  }
  if (!previous.empty() && fs::exists(path)) {
    std::error_code ec;
    fs::rename(path, previous, ec);
    if (ec) throw IoError(path.string() + ": cannot keep the previous checkpoint as " + previous.string() + ": " + ec.message());
  }
  out.commit();
  fsync_folder(path);
}

bool is_checkpoint_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const h5::File h = h5::File::open_read(path);
    return h.has_attribute("/", "format") && h.read_string("/", "format") == kCheckpointFormat;
  } catch (const std::exception&) {
    return false;  // not HDF5 (a scene, a JSON) or unreadable: not ours
  }
}

Archive read_checkpoint(const fs::path& path) {
  const h5::File h = h5::File::open_read(path);
  const std::string p = path.string();
  if (!h.has_attribute("/", "format") || h.read_string("/", "format") != kCheckpointFormat)
    throw IoError(p + ": not a checkpoint file (root attribute format = \"" + kCheckpointFormat + "\" expected)");
  const std::int64_t v = h.read_int("/", "format_version");
  if (v != kCheckpointFormatVersion)
    throw IoError(p + ": checkpoint format version " + std::to_string(v) + ", this simulate reads version " +
                  std::to_string(kCheckpointFormatVersion));
  Archive a;
  a.source = p;
  for (const auto& n : h.members("/real")) a.put(key_of(n), h.read<double>("/real/" + n));
  for (const auto& n : h.members("/int")) a.put_ints(key_of(n), h.read<std::int64_t>("/int/" + n));
  for (const auto& n : h.members("/text")) {
    const auto bytes = h.read<std::uint8_t>("/text/" + n);
    a.put_text(key_of(n), std::string(bytes.begin(), bytes.end()));
  }
  return a;
}

}  // namespace tbc
