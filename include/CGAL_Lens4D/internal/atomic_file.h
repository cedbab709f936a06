// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Internal: a file written completely or not at all. The content goes to a uniquely named
// temporary file in the directory of the target ("<target>.tmp-XXXXXX"); `commit()` checks that
// every byte was written and renames the temporary file onto the target (an atomic replacement
// on POSIX file systems). Until then an existing target keeps its old content, and a writer that
// throws or returns early leaves nothing behind: the destructor removes the temporary file.

#ifndef CGAL_LENS4D_INTERNAL_ATOMIC_FILE_H
#define CGAL_LENS4D_INTERNAL_ATOMIC_FILE_H

#include <CGAL_Lens4D/Error.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <ostream>
#include <random>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace CGAL {
namespace Lens4D {
namespace internal {

/// An output file that appears under its final name only once it is complete.
///
/// Usage:
/// \code
///   Atomic_output_file file(path);   // throws IO_ERROR if the directory does not exist
///   file.stream() << ...;            // write everything
///   file.commit();                   // throws IO_ERROR if a write failed; then `path` exists
/// \endcode
/// A file that is destroyed without `commit()` (an exception, an early return) removes its
/// temporary file and leaves the target untouched.
///
/// The new file gets the permissions 0666 minus the umask, like a file made by std::ofstream.
/// Without `sync_to_disk`, atomicity holds against readers and against the failure of the
/// process; with it, the data are also flushed to the disk (fsync) before the rename, so that
/// a power loss cannot leave a renamed but empty file.
class Atomic_output_file {
public:
  /// Creates the temporary file next to `path` and opens the stream (binary mode, 1 MiB buffer).
  /// Throws `Error` (IO_ERROR, naming `path`) when the directory of `path` does not exist or the
  /// temporary file cannot be created (permissions, read-only file system, ...).
  explicit Atomic_output_file(const std::string& path, bool sync_to_disk = false)
      : path_(path), sync_(sync_to_disk), buffer_(new char[buffer_size]) {
    if (path.empty()) throw Error(Error_code::IO_ERROR, "cannot write a file with an empty path");
    create_temporary();
    stream_.rdbuf()->pubsetbuf(buffer_.get(), buffer_size);
    stream_.open(temporary_, std::ios::out | std::ios::binary | std::ios::trunc);
    if (!stream_) {
      const int err = errno;
      std::remove(temporary_.c_str());
      done_ = true;
      fail("cannot open the temporary file '" + temporary_ + "'", err);
    }
  }

  Atomic_output_file(const Atomic_output_file&) = delete;
  Atomic_output_file& operator=(const Atomic_output_file&) = delete;

  /// Removes the temporary file unless `commit()` succeeded. Never throws.
  ~Atomic_output_file() { discard(); }

  /// The stream to write the content to. Write errors are detected by `commit()`.
  std::ostream& stream() { return stream_; }

  /// The final path given to the constructor.
  const std::string& path() const { return path_; }

  /// The path of the temporary file (it exists until `commit()` or `discard()`).
  const std::string& temporary_path() const { return temporary_; }

  /// True once `commit()` succeeded.
  bool committed() const { return committed_; }

  /// Flushes and closes the stream, checks that every write succeeded (optionally syncs to
  /// disk) and renames the temporary file onto `path()`, replacing an existing file.
  /// Throws `Error` (IO_ERROR, naming `path()`) when a write failed (disk full, ...), when the
  /// rename fails (for instance `path()` names a directory) or when the file was already
  /// committed or discarded; in every failure the temporary file is removed.
  void commit() {
    if (done_)
      throw Error(Error_code::IO_ERROR,
                  "cannot commit '" + path_ + "' twice or after discard(): the file is closed");
    errno = 0;
    stream_.flush();
    const bool written = static_cast<bool>(stream_);
    int err = errno;
    stream_.close();
    if (!written || stream_.fail()) {
      if (err == 0) err = errno;
      discard();
      fail("writing failed", err);
    }
    if (sync_) {
      const int fd = ::open(temporary_.c_str(), O_RDONLY);
      if (fd < 0 || ::fsync(fd) != 0) {
        err = errno;
        if (fd >= 0) ::close(fd);
        discard();
        fail("cannot sync the data to disk", err);
      }
      ::close(fd);
    }
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
      err = errno;
      discard();
      fail("cannot rename the temporary file '" + temporary_ + "' onto it", err);
    }
    done_ = true;
    committed_ = true;
  }

  /// Closes the stream and removes the temporary file now (no effect after `commit()`).
  /// Never throws.
  void discard() noexcept {
    if (done_) return;
    done_ = true;
    try {
      if (stream_.is_open()) stream_.close();
    } catch (...) {
    }
    std::remove(temporary_.c_str());
  }

private:
  static constexpr std::size_t buffer_size = std::size_t(1) << 20;

  [[noreturn]] void fail(const std::string& what, int err) const {
    std::string message = "cannot write '" + path_ + "': " + what;
    if (err != 0) message += std::string(" (") + std::strerror(err) + ")";
    throw Error(Error_code::IO_ERROR, message);
  }

  // Creates "<path>.tmp-XXXXXX" with O_EXCL (so two writers never share a temporary file) and
  // mode 0666 minus the umask.
  void create_temporary() {
    static std::atomic<unsigned long> counter{0};
    static const char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    std::mt19937_64 rng(
        static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
        (static_cast<std::uint64_t>(::getpid()) << 32) ^ counter.fetch_add(1));
    int err = 0;
    for (int attempt = 0; attempt < 100; ++attempt) {
      std::string name = path_ + ".tmp-";
      for (int i = 0; i < 6; ++i)
        name += alphabet[rng() % (sizeof(alphabet) - 1)];
      const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
      if (fd >= 0) {
        ::close(fd);
        temporary_ = name;
        return;
      }
      err = errno;
      if (err != EEXIST) break;
    }
    done_ = true;
    if (err == ENOENT || err == ENOTDIR) fail("its directory does not exist", err);
    fail("cannot create a temporary file next to it", err);
  }

  std::string path_;
  std::string temporary_;
  bool sync_;
  bool done_ = false;
  bool committed_ = false;
  std::unique_ptr<char[]> buffer_;
  std::ofstream stream_;
};

} // namespace internal
} // namespace Lens4D
} // namespace CGAL

#endif // CGAL_LENS4D_INTERNAL_ATOMIC_FILE_H
