// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Atomic_output_file: a file appears complete under its name or not at all.

#include "test_mesh_io_helpers.h"

#include <CGAL_Lens4D/internal/atomic_file.h>

using namespace lens4d_mesh_io_test;
using CGAL::Lens4D::internal::Atomic_output_file;

BOOST_AUTO_TEST_SUITE(atomic_file)

BOOST_AUTO_TEST_CASE(commit_creates_the_file_and_removes_the_temporary) {
  const std::string dir = scratch_dir("atomic_commit");
  const std::string path = dir + "/a.txt";
  {
    Atomic_output_file f(path);
    BOOST_TEST(f.temporary_path().rfind(path + ".tmp-", 0) == 0u);
    BOOST_TEST(fs::exists(f.temporary_path()));
    BOOST_TEST(!fs::exists(path));
    f.stream() << "hello\n";
    f.commit();
    BOOST_TEST(f.committed());
  }
  BOOST_TEST(read_text(path) == "hello\n");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"a.txt"});
  // The permissions follow the umask like std::ofstream (not the 0600 of mkstemp).
  const auto perms = fs::status(path).permissions();
  BOOST_TEST(((perms & fs::perms::owner_read) != fs::perms::none));
  BOOST_TEST(((perms & fs::perms::owner_write) != fs::perms::none));
}

BOOST_AUTO_TEST_CASE(without_commit_nothing_is_left_and_the_old_file_is_kept) {
  const std::string dir = scratch_dir("atomic_abandon");
  const std::string path = dir + "/a.txt";
  {
    Atomic_output_file f(path);
    f.stream() << "never seen";
  }
  BOOST_TEST(entries(dir).empty());

  write_text(path, "old");
  {
    Atomic_output_file f(path);
    f.stream() << "new content";
    BOOST_TEST(read_text(path) == "old"); // not replaced before commit()
  }
  BOOST_TEST(read_text(path) == "old");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"a.txt"});

  {
    Atomic_output_file f(path);
    f.stream() << "new content";
    f.commit();
  }
  BOOST_TEST(read_text(path) == "new content");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"a.txt"});
}

BOOST_AUTO_TEST_CASE(two_files_for_the_same_target_get_distinct_temporaries) {
  const std::string dir = scratch_dir("atomic_two");
  Atomic_output_file a(dir + "/x"), b(dir + "/x");
  BOOST_TEST(a.temporary_path() != b.temporary_path());
  a.stream() << "a";
  b.stream() << "b";
  a.commit();
  b.commit();
  BOOST_TEST(read_text(dir + "/x") == "b");
  BOOST_TEST(entries(dir) == std::vector<std::string>{"x"});
}

BOOST_AUTO_TEST_CASE(missing_directory_is_an_io_error_naming_the_path) {
  const std::string dir = scratch_dir("atomic_missing");
  const std::string path = dir + "/no/such/dir/a.txt";
  BOOST_CHECK_EXCEPTION(Atomic_output_file f(path), Error, Has_code(Error_code::IO_ERROR, path));
  BOOST_TEST(entries(dir).empty());
  BOOST_CHECK_EXCEPTION(Atomic_output_file f(""), Error, Has_code(Error_code::IO_ERROR));
}

BOOST_AUTO_TEST_CASE(renaming_onto_a_directory_fails_cleanly) {
  const std::string dir = scratch_dir("atomic_onto_dir");
  fs::create_directories(dir + "/sub");
  Atomic_output_file f(dir + "/sub");
  f.stream() << "x";
  BOOST_CHECK_EXCEPTION(f.commit(), Error, Has_code(Error_code::IO_ERROR, dir + "/sub"));
  BOOST_TEST(entries(dir) == std::vector<std::string>{"sub"});
  BOOST_CHECK_EXCEPTION(f.commit(), Error, Has_code(Error_code::IO_ERROR)); // closed now
}

BOOST_AUTO_TEST_CASE(a_failed_write_is_an_io_error_and_leaves_nothing) {
  const std::string dir = scratch_dir("atomic_failed_stream");
  {
    Atomic_output_file f(dir + "/a.txt");
    f.stream() << "partial";
    f.stream().setstate(std::ios::badbit); // the state a failed write (disk full) leaves
    BOOST_CHECK_EXCEPTION(f.commit(), Error, Has_code(Error_code::IO_ERROR, "writing failed"));
  }
  BOOST_TEST(entries(dir).empty());
}

BOOST_AUTO_TEST_CASE(sync_to_disk_commits_too) {
  const std::string dir = scratch_dir("atomic_sync");
  Atomic_output_file f(dir + "/s.txt", true);
  f.stream() << "synced";
  f.commit();
  BOOST_TEST(read_text(dir + "/s.txt") == "synced");
}

BOOST_AUTO_TEST_SUITE_END()
