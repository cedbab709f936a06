// The harness of the hostile-input table: lens4d as a child process (fork + exec, so that ''
// and '/' reach it verbatim), a snapshot of an output path, leftovers beside it, and one row.
#ifndef LENS4D_HOSTILE_SUPPORT_H
#define LENS4D_HOSTILE_SUPPORT_H

#include <boost/test/unit_test.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace hostile {

namespace fs = std::filesystem;

using Args = std::vector<std::string>;

struct Result {
  int status = -1; // exit status, or 128 + signal
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Child_options {
  std::vector<std::pair<std::string, std::string>> env;
  long memory_limit = 0; // bytes of address space (RLIMIT_AS); 0: none
};

inline pid_t spawn(const Args& args, const std::string& tag, const Child_options& o = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open((tag + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((tag + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    for (const auto& e : o.env)
      setenv(e.first.c_str(), e.second.c_str(), 1);
    if (o.memory_limit > 0) {
      struct rlimit rl = {rlim_t(o.memory_limit), rlim_t(o.memory_limit)};
      setrlimit(RLIMIT_AS, &rl);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(LENS4D_PROGRAM));
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(LENS4D_PROGRAM, argv.data());
    _exit(127);
  }
  return pid;
}

inline Result wait_for(pid_t pid, const std::string& tag) {
  int rc = 0;
  waitpid(pid, &rc, 0);
  Result r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : WIFSIGNALED(rc) ? 128 + WTERMSIG(rc) : -1;
  r.out = slurp(tag + ".out");
  r.err = slurp(tag + ".err");
  return r;
}

inline Result run(const Args& args, const Child_options& o = {}) {
  return wait_for(spawn(args, "child", o), "child");
}

// The state of an output path: absent, or each file with its size and content hash.
inline std::map<std::string, std::string> snapshot(const std::string& path) {
  std::map<std::string, std::string> s;
  std::error_code ec;
  if (!fs::exists(path, ec)) return s;
  if (!fs::is_directory(path, ec)) {
    s[""] = slurp(path);
    return s;
  }
  for (const auto& e : fs::recursive_directory_iterator(path, ec))
    s[e.path().string()] = e.is_directory() ? "<dir>" : slurp(e.path().string());
  s["<exists>"] = "";
  return s;
}

// Leftovers of a run into `path`: ".NAME.tmp-*", ".NAME.old-*" or ".NAME.lock" beside it.
inline std::vector<std::string> leftovers(const std::string& path) {
  std::vector<std::string> l;
  fs::path p(path);
  while (!p.empty() && !p.has_filename())
    p = p.parent_path();
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") return l;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("." + name + ".", 0) == 0) l.push_back(e.path().string());
  }
  return l;
}

enum class Expect { NOTHING_WRITTEN, WRITTEN };

struct Row {
  std::string group, name;
  Args args;
  int status;
  std::string fragment; // in stderr (or stdout for a success)
  std::string output;   // the output path the row watches ("" : none)
  Expect expect = Expect::NOTHING_WRITTEN;
  std::function<void()> setup = {};
  Child_options child = {};
  std::function<void(const Result&)> check = {};
};

// One reason line "lens4d...: ..." on stderr, the last line, containing `fragment`.
inline void check_message(const Result& r, const std::string& fragment) {
  std::istringstream in(r.err);
  std::string line, last;
  int reasons = 0;
  while (std::getline(in, line)) {
    if (line.rfind("lens4d", 0) == 0) ++reasons;
    if (!line.empty()) last = line;
  }
  BOOST_TEST(reasons == 1, "not one reason line: " << r.err);
  BOOST_TEST(last.rfind("lens4d", 0) == 0, "the reason is not the last line: " << r.err);
  BOOST_TEST(last.find(fragment) != std::string::npos,
             "'" << fragment << "' not in the reason: " << r.err);
}

inline void run_row(const Row& row) {
  BOOST_TEST_CONTEXT(row.group << " / " << row.name) {
    if (row.setup) row.setup();
    const auto before =
        row.output.empty() ? std::map<std::string, std::string>() : snapshot(row.output);
    const Result r = run(row.args, row.child);
    BOOST_TEST(r.status == row.status, "exit " << r.status << ", stderr: " << r.err);
    if (row.status != 0)
      check_message(r, row.fragment);
    else if (!row.fragment.empty())
      BOOST_TEST((r.out + r.err).find(row.fragment) != std::string::npos, r.out << r.err);
    if (!row.output.empty()) {
      if (row.expect == Expect::NOTHING_WRITTEN)
        BOOST_TEST((snapshot(row.output) == before), row.output << " was changed");
      else
        BOOST_TEST(fs::exists(row.output), row.output << " was not written");
      const std::vector<std::string> l = leftovers(row.output);
      BOOST_TEST(l.empty(), "left behind: " << (l.empty() ? "" : l[0]));
    }
    if (row.check) row.check(r);
  }
}

} // namespace hostile

#endif
