// lens4d: all-or-nothing outputs. Every subcommand writes into a temporary folder beside its
// output ("PARENT/.NAME.tmp-PID") and moves it into place at the end, so that a failure, a
// signal or a second run never leaves a partial or mixed result:
//   - a non-empty existing output is refused (usage error) unless `overwrite`, which replaces
//     it whole (old renamed aside, new renamed in, old removed);
//   - a lock ("PARENT/.NAME.lock", flock) makes a second run into the same output fail at once;
//   - SIGINT/SIGTERM remove the temporary folder and the lock, then exit with 128 + signal;
//   - no output may be an input: inputs are compared with the output by file identity
//     (st_dev, st_ino), the output folder itself, the files in it and the folders above inputs;
//   - an empty path, "/" or a path naming the root or the working folder's ancestors is refused.
#ifndef LENS4D_OUTPUT_H
#define LENS4D_OUTPUT_H

#include <string>
#include <vector>

namespace lens4d {

/// Where a subcommand writes: `file(name)` inside the temporary folder, `commit()` at the end.
class Output_folder {
public:
  /// `single_file`: the output is one file (lens4d apply) written as `file(basename)`; else a
  /// folder. `inputs` are the paths the run reads (missing ones are ignored). Throws
  /// Usage_error (path refused, not empty without --overwrite, an input is an output) or
  /// CGAL::Lens4D::Error (IO_ERROR: the lock is held, a folder cannot be created).
  Output_folder(const std::string& path, bool overwrite, const std::vector<std::string>& inputs,
                bool single_file = false);
  Output_folder(const Output_folder&) = delete;
  Output_folder& operator=(const Output_folder&) = delete;
  /// Without commit(): removes the temporary folder (and parents it created). Never throws.
  ~Output_folder();

  /// The path to write output `name` to (in the temporary folder).
  std::string file(const std::string& name) const;
  /// The last component of the output path (the file name of a single-file output).
  const std::string& name() const { return name_; }
  /// The temporary folder.
  const std::string& temporary() const { return tmp_; }
  /// Moves the result into place (signals blocked meanwhile). Throws IO_ERROR on failure, in
  /// which case the previous output (with --overwrite) is put back.
  void commit();

private:
  void check_inputs(const std::vector<std::string>& inputs) const;
  void take_lock();
  void cleanup() noexcept;

  std::string path_, parent_, name_, tmp_, lock_;
  bool overwrite_, single_file_, committed_ = false;
  int lock_fd_ = -1;
  std::vector<std::string> created_parents_;
};

/// The test hook LENS4D_FAIL_AFTER_OUTPUTS=N: throws an IO_ERROR once N outputs are written,
/// to check that a failure late in the write stage leaves nothing (the hostile-input tests).
void check_test_failure_hook(std::size_t outputs_written);

} // namespace lens4d

#endif
