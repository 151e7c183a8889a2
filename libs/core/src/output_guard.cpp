// The run's list of inputs and outputs: collisions refused up front, outputs published together.
#include "tbc/core/output_guard.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>

#include "tbc/core/errors.hpp"

namespace tbc {
namespace fs = std::filesystem;

namespace {
std::mutex g_mutex;
OutputPlan* g_active = nullptr;

bool is_within(const fs::path& inner, const fs::path& folder) {
  auto f = folder.begin(), i = inner.begin();
  for (; f != folder.end(); ++f, ++i)
    if (i == inner.end() || *i != *f) return false;
  return i != inner.end();
}

std::string kind_of(const fs::path& p) {
  const auto s = fs::status(p);
  if (fs::is_directory(s)) return "a folder";
  if (fs::is_fifo(s)) return "a FIFO";
  if (fs::is_socket(s)) return "a socket";
  if (fs::is_block_file(s) || fs::is_character_file(s)) return "a device";
  return "not a regular file";
}
}  // namespace

fs::path resolved_path(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) p = path;
  // Follow a symbolic last component by hand: weakly_canonical leaves a dangling one as it is,
  // and writing through it would create its target.
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path t = fs::read_symlink(p, ec);
    if (ec) break;
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  fs::path r = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : r;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if (!ec) return eq;
  }
  return resolved_path(a) == resolved_path(b);
}

void require_regular_file(const fs::path& path, const std::string& role) {
  std::error_code ec;
  if (!path.empty() && fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(role + " " + path.string() + ": is " + kind_of(path) + "; expected a regular file");
}

OutputPlan::~OutputPlan() {
  // A normal return that forgot commit() must not drop finished outputs without a word.
  if (active_ && !committed_ && std::uncaught_exceptions() <= uncaught_at_check_) {
    try {
      commit();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
    }
  }
  std::lock_guard lock(g_mutex);
  if (g_active == this) g_active = nullptr;
  if (committed_) return;
  std::error_code ec;
  for (const auto& [target, temp] : pending_) fs::remove(temp, ec);
}

void OutputPlan::add(const fs::path& path, std::string role, Kind kind) {
  if (path.empty()) return;
  if (active_) throw std::logic_error("OutputPlan: " + role + " added after check()");
  entries_.push_back({path, {}, std::move(role), kind, false, {}});
}

void OutputPlan::input(const fs::path& path, std::string role) { add(path, std::move(role), Kind::kInput); }
void OutputPlan::output(const fs::path& path, std::string role) { add(path, std::move(role), Kind::kOutput); }
void OutputPlan::side_output(const fs::path& path, std::string role) { add(path, std::move(role), Kind::kSide); }
void OutputPlan::output_folder(const fs::path& path, std::string role) { add(path, std::move(role), Kind::kFolder); }

void OutputPlan::check() {
  // Resolved and identified once: a vtk series lists one output per frame.
  for (auto& e : entries_) {
    e.resolved = resolved_path(e.path);
    struct stat st{};
    e.exists = ::stat(e.path.c_str(), &st) == 0;
    if (e.exists) e.id = {static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino)};
  }
  auto named = [](const Entry& e) { return e.role + " " + e.path.string(); };
  for (std::size_t j = 0; j < entries_.size(); ++j) {
    const Entry& out = entries_[j];
    if (out.kind == Kind::kInput) continue;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const Entry& other = entries_[i];
      if (i == j || (other.kind != Kind::kInput && i > j)) continue;  // each pair of outputs once
      const bool same = out.exists && other.exists ? out.id == other.id : out.resolved == other.resolved;
      if (same && other.kind == Kind::kInput)
        throw InputError(named(out) + ": is " + other.role +
                         (other.path.string() != out.path.string() ? " (" + other.path.string() + ")" : std::string()) +
                         "; an output must not overwrite an input: give another path");
      if (same)
        throw InputError(named(out) + ": is also " + other.role +
                         (other.path.string() != out.path.string() ? " (" + other.path.string() + ")" : std::string()) +
                         "; each output needs a path of its own");
      if (out.kind == Kind::kFolder && is_within(other.resolved, out.resolved))
        throw InputError(named(other) + ": lies in " + named(out) +
                         ", a folder the run fills and removes; give the file another place or the run another output");
      if (other.kind == Kind::kFolder && out.kind != Kind::kFolder && is_within(out.resolved, other.resolved))
        throw InputError(named(out) + ": lies in " + named(other) +
                         ", a folder the run fills and removes; give the file another place");
    }
  }
  std::set<fs::path> checked_dirs;
  for (const Entry& e : entries_) {
    std::error_code ec;
    if (e.kind == Kind::kInput) {
      // A FIFO or a device would block the reader or feed it without end: refused here, at once.
      require_regular_file(e.path, e.role);
      continue;
    }
    if (e.kind == Kind::kFolder) {
      if (fs::exists(e.path, ec) && !fs::is_directory(e.path, ec))
        throw InputError(named(e) + ": exists and is not a folder; remove it or give the run another output");
    } else if (fs::exists(e.path, ec) && !fs::is_regular_file(e.path, ec)) {
      throw InputError(named(e) + ": is " + kind_of(e.path) + "; expected the path of a file to write");
    }
    const fs::path dir = e.path.has_parent_path() ? e.path.parent_path() : fs::path(".");
    if (!checked_dirs.insert(dir).second) continue;
    if (!fs::exists(dir, ec)) throw InputError(named(e) + ": output directory '" + dir.string() + "' does not exist");
    if (!fs::is_directory(dir, ec)) throw InputError(named(e) + ": '" + dir.string() + "' is not a folder");
    // Create and remove a file there: the only test that also holds for root and for /proc.
    const fs::path probe = dir / (".tbc-write-check." + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) {
      const int err = errno;
      if (err != EEXIST)
        throw InputError(named(e) + ": cannot write in the folder '" + dir.string() + "' (" + std::strerror(err) + ")");
    } else {
      ::close(fd);
      ::unlink(probe.c_str());
    }
  }
  std::lock_guard lock(g_mutex);
  if (g_active && g_active != this) throw std::logic_error("OutputPlan: a second plan made active");
  g_active = this;
  active_ = true;
  uncaught_at_check_ = std::uncaught_exceptions();
}

void OutputPlan::commit() {
  {
    std::lock_guard lock(g_mutex);
    if (g_active == this) g_active = nullptr;
  }
  std::vector<fs::path> done;
  for (std::size_t k = 0; k < pending_.size(); ++k) {
    std::error_code ec;
    fs::rename(pending_[k].second, pending_[k].first, ec);
    if (ec) {  // none or all: take back the ones already in place, drop the rest
      std::error_code ignore;
      for (const auto& d : done) fs::remove(d, ignore);
      for (std::size_t m = k; m < pending_.size(); ++m) fs::remove(pending_[m].second, ignore);
      committed_ = true;
      throw IoError(pending_[k].first.string() + ": cannot rename the temporary file into place (" + ec.message() +
                    "); no output of this run was kept");
    }
    done.push_back(pending_[k].first);
  }
  committed_ = true;
  for (auto& action : after_) action();
  after_.clear();
}

bool OutputPlan::defer(const fs::path& target, const fs::path& temp) {
  std::lock_guard lock(g_mutex);
  if (!g_active) return false;
  const fs::path r = resolved_path(target);
  for (const Entry& e : g_active->entries_)
    if (e.kind == Kind::kOutput && e.resolved == r) {
      g_active->pending_.emplace_back(target, temp);
      return true;
    }
  return false;
}

void OutputPlan::after_commit(std::function<void()> action) {
  {
    std::lock_guard lock(g_mutex);
    if (g_active) {
      g_active->after_.push_back(std::move(action));
      return;
    }
  }
  action();
}

}  // namespace tbc
