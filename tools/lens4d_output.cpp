#include "lens4d_output.h"

#include "lens4d_common.h"

#include <CGAL_Lens4D/Error.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace L4 = CGAL::Lens4D;
namespace fs = std::filesystem;

namespace lens4d {

namespace {

// What the signal handler removes: pre-built paths, so that it allocates nothing.
char g_tmp[4096];
char g_lock[4096];
volatile std::sig_atomic_t g_active = 0;

// Removes the flat folder `dir` (the temporary output folder holds files only) with
// async-signal-safe calls: open, getdents64, unlinkat, rmdir.
void remove_flat_folder(const char* dir) {
  for (int round = 0; round < 4; ++round) {
    const int fd = ::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buf[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        // struct linux_dirent64: ino (8), off (8), reclen (2), type (1), name
        unsigned short reclen;
        std::memcpy(&reclen, buf + off + 16, sizeof reclen);
        const char* name = buf + off + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(fd, name, 0);
        off += reclen;
      }
    }
    ::close(fd);
    if (::rmdir(dir) == 0 || errno == ENOENT) return;
  }
}

extern "C" void on_signal(int sig) {
  if (g_active) {
    remove_flat_folder(g_tmp);
    ::unlink(g_lock);
  }
  ::_exit(128 + sig);
}

void install_signal_handlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    sigaction(sig, &sa, nullptr);
}

void block_signals(bool block) {
  sigset_t s;
  sigemptyset(&s);
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    sigaddset(&s, sig);
  sigprocmask(block ? SIG_BLOCK : SIG_UNBLOCK, &s, nullptr);
}

[[noreturn]] void io_error(const std::string& what, int err = 0) {
  throw L4::Error(L4::Error_code::IO_ERROR, err ? what + " (" + std::strerror(err) + ")" : what);
}

bool identity(const std::string& p, struct stat& st) {
  return ::stat(p.c_str(), &st) == 0;
}

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

/// Whether `p` or one of the folders above it (after resolving links) is the file `target`.
bool lies_in(const std::string& p, const struct stat& target) {
  std::error_code ec;
  fs::path q = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return false;
  for (;;) {
    struct stat st;
    if (identity(q.string(), st) && same_file(st, target)) return true;
    if (!q.has_relative_path()) return false;
    q = q.parent_path();
  }
}

bool is_empty_folder(const std::string& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

// Removes leftovers of killed runs into this output ("PARENT/.NAME.tmp-*", ".NAME.old-*"); only
// called with the lock held, so that no live run owns them.
void remove_stale(const std::string& parent, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("." + name + ".tmp-", 0) == 0 || n.rfind("." + name + ".old-", 0) == 0)
      fs::remove_all(e.path(), ec);
  }
}

} // namespace

Output_folder::Output_folder(const std::string& path, bool overwrite,
                             const std::vector<std::string>& inputs, bool single_file)
    : path_(path), overwrite_(overwrite), single_file_(single_file) {
  const std::string what = single_file ? "output file" : "output folder";
  if (path.empty()) throw Usage_error("the " + what + " path is empty (-o '')");
  std::string p = path;
  while (p.size() > 1 && p.back() == '/')
    p.pop_back();
  if (p.find_first_not_of('/') == std::string::npos)
    throw Usage_error("the " + what + " '" + path + "' is the root folder");
  const std::size_t slash = p.find_last_of('/');
  name_ = slash == std::string::npos ? p : p.substr(slash + 1);
  parent_ = slash == std::string::npos ? "." : slash == 0 ? "/" : p.substr(0, slash);
  if (name_ == "." || name_ == "..")
    throw Usage_error("the " + what + " '" + path + "' must name a folder of its own, not . or ..");
  path_ = parent_ + "/" + name_;
  struct stat out;
  const bool exists = identity(path_, out);
  if (exists && !single_file && !S_ISDIR(out.st_mode))
    throw Usage_error("the output folder '" + path + "' exists and is not a folder");
  if (exists && single_file && S_ISDIR(out.st_mode))
    throw Usage_error("the output file '" + path + "' is a folder");
  if (exists && lies_in(".", out))
    throw Usage_error("the " + what + " '" + path +
                      "' is the working folder or above it: it would be replaced");
  if (exists) check_inputs(inputs);
  try {
    // create the missing folders above the output (removed again on failure)
    std::vector<std::string> missing;
    for (fs::path q = parent_; !q.empty() && !fs::exists(q); q = q.parent_path())
      missing.push_back(q.string());
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (::mkdir(it->c_str(), 0755) != 0 && errno != EEXIST)
        io_error("cannot create the folder '" + *it + "' for '" + path + "'", errno);
      created_parents_.push_back(*it);
    }
    take_lock();
    if (exists && !overwrite && !(single_file ? false : is_empty_folder(path_)))
      throw Usage_error("the " + what + " '" + path +
                        "' exists and is not empty: give --overwrite to replace it whole");
    remove_stale(parent_, name_);
    tmp_ = parent_ + "/." + name_ + ".tmp-" + std::to_string(::getpid());
    if (tmp_.size() >= sizeof g_tmp || lock_.size() >= sizeof g_lock)
      throw Usage_error("the " + what + " path '" + path + "' is too long");
    block_signals(true);
    std::strcpy(g_tmp, tmp_.c_str());
    std::strcpy(g_lock, lock_.c_str());
    g_active = 1;
    install_signal_handlers();
    block_signals(false);
    if (::mkdir(tmp_.c_str(), 0755) != 0)
      io_error("cannot create the temporary folder '" + tmp_ + "' beside '" + path + "'", errno);
  } catch (...) {
    cleanup();
    throw;
  }
}

void Output_folder::check_inputs(const std::vector<std::string>& inputs) const {
  struct stat out;
  if (!identity(path_, out)) return;
  for (const std::string& in : inputs) {
    struct stat st;
    if (in.empty() || !identity(in, st)) continue;
    if (same_file(st, out))
      throw Usage_error("the output '" + path_ + "' is the input '" + in +
                        "': write the result elsewhere");
    if (!single_file_ && lies_in(in, out))
      throw Usage_error("the input '" + in + "' lies in the output folder '" + path_ +
                        "', which the run replaces: write the result elsewhere");
  }
}

void Output_folder::take_lock() {
  lock_ = parent_ + "/." + name_ + ".lock";
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) io_error("cannot create the lock file '" + lock_ + "'", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK)
        io_error("another lens4d run is writing '" + path_ + "' (it holds the lock '" + lock_ +
                 "'); wait for it or choose another -o");
      io_error("cannot lock '" + lock_ + "'", err);
    }
    // the previous holder may have removed the file between our open and flock: retry
    struct stat a, b;
    if (::fstat(fd, &a) == 0 && identity(lock_, b) && same_file(a, b)) {
      lock_fd_ = fd;
      return;
    }
    ::close(fd);
  }
  io_error("cannot take the lock '" + lock_ + "' (it keeps changing)");
}

std::string Output_folder::file(const std::string& name) const {
  return tmp_ + "/" + name;
}

void Output_folder::commit() {
  block_signals(true);
  struct Unblock {
    ~Unblock() { block_signals(false); }
  } unblock;
  if (single_file_) {
    if (std::rename(file(name_).c_str(), path_.c_str()) != 0)
      io_error("cannot move the result into '" + path_ + "'", errno);
  } else {
    const std::string old = parent_ + "/." + name_ + ".old-" + std::to_string(::getpid());
    bool moved_aside = false;
    if (is_empty_folder(path_)) {
      ::rmdir(path_.c_str());
    } else if (fs::exists(path_)) {
      if (std::rename(path_.c_str(), old.c_str()) != 0)
        io_error("cannot move the previous '" + path_ + "' aside", errno);
      moved_aside = true;
    }
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
      const int err = errno;
      if (moved_aside) std::rename(old.c_str(), path_.c_str());
      io_error("cannot move the result into '" + path_ + "'", err);
    }
    std::error_code ec;
    if (moved_aside) fs::remove_all(old, ec);
  }
  committed_ = true;
  created_parents_.clear();
  cleanup();
}

void Output_folder::cleanup() noexcept {
  block_signals(true);
  std::error_code ec;
  if (!tmp_.empty()) fs::remove_all(tmp_, ec);
  g_active = 0;
  block_signals(false);
  if (lock_fd_ >= 0) {
    ::unlink(lock_.c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
  for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it)
    ::rmdir(it->c_str());
  created_parents_.clear();
}

Output_folder::~Output_folder() {
  cleanup();
}

void check_test_failure_hook(std::size_t outputs_written) {
  const char* n = std::getenv("LENS4D_FAIL_AFTER_OUTPUTS");
  if (n && std::strtoul(n, nullptr, 10) == outputs_written)
    io_error("LENS4D_FAIL_AFTER_OUTPUTS=" + std::string(n) + ": a failure after " +
             std::to_string(outputs_written) + " outputs (test hook)");
}

} // namespace lens4d
