// Temporary-name-then-rename output, with fsync so that the rename publishes complete data.
#include "tbc/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/output_guard.hpp"

namespace tbc {
namespace fs = std::filesystem;

namespace {
fs::path make_temp_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  fs::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return tmp;
}

void fsync_path(const fs::path& p) {
  int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) throw IoError(p.string() + ": cannot open for fsync: " + std::strerror(errno));
  int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw IoError(p.string() + ": fsync failed: " + std::strerror(errno));
}
}  // namespace

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)), temp_(make_temp_name(target_)) {
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw IoError(target_.string() + ": output directory '" + dir.string() + "' does not exist");
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  if (!fs::exists(temp_)) throw IoError(target_.string() + ": nothing was written");
  fsync_path(temp_);
  // An output of the run's plan is renamed with the others, at the plan's commit.
  if (OutputPlan::defer(target_, temp_)) {
    committed_ = true;
    return;
  }
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw IoError(target_.string() + ": cannot rename temporary file: " + ec.message());
  committed_ = true;
}

void write_file_atomic(const fs::path& target, const std::function<void(const fs::path&)>& writer) {
  AtomicOutput out(target);
  writer(out.temp_path());
  out.commit();
}

void write_text_atomic(const fs::path& target, const std::string& text) {
  write_file_atomic(target, [&](const fs::path& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw IoError(target.string() + ": cannot open for writing");
    f << text;
    f.flush();
    if (!f) throw IoError(target.string() + ": write failed");
  });
}

}  // namespace tbc

namespace tbc {
void check_output_path(const std::filesystem::path& target, const std::string& flag) {
  const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir))
    throw InputError(flag + " " + target.string() + ": output directory '" + dir.string() + "' does not exist");
}
}  // namespace tbc
