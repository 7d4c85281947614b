#pragma once
// Helpers of the bench tests: a scratch folder per test, running the CLI (or a
// script) as a child process with its output captured, reading JSON Lines.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "exsched/runner/jobs.hpp"
#include "test_support.hpp"

extern char** environ;

namespace exsched::bench_test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed at the end of the test.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("exsched-bench-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_, ec);  // kept for inspection on failure
  }
  fs::path operator/(const std::string& name) const { return dir_ / name; }
  const fs::path& path() const { return dir_; }

 private:
  fs::path dir_;
};

/// What `runner::expand` needs in a test: generated instances cached under
/// `tmp`, notes kept in `notes` when given.
inline runner::ExpandContext expand_context(const Scratch& tmp, std::vector<std::string>* notes = nullptr) {
  runner::ExpandContext ctx;
  ctx.cache_dir = (tmp / "instances").string();
  ctx.note = [notes](const std::string& s) {
    if (notes) notes->push_back(s);
  };
  return ctx;
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Ran {
  int code = -1;
  std::string out, err;
};

/// Starts argv (argv[0] a path) with stdout/stderr to files; returns the pid.
inline pid_t spawn(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err,
                   const std::vector<std::string>& extra_env = {}) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> args = argv;
  std::vector<char*> av;
  for (auto& a : args) av.push_back(a.data());
  av.push_back(nullptr);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  std::vector<char*> ev;
  for (auto& e : env) ev.push_back(e.data());
  ev.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, av[0], &fa, nullptr, av.data(), ev.data());
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

inline Ran run(const std::vector<std::string>& argv, const fs::path& scratch,
               const std::vector<std::string>& extra_env = {}) {
  const fs::path out = scratch / "run.stdout", err = scratch / "run.stderr";
  Ran r;
  const pid_t pid = spawn(argv, out, err, extra_env);
  if (pid < 0) return r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// `exsched ARGS...`
inline Ran cli(const std::vector<std::string>& args, const fs::path& scratch,
               const std::vector<std::string>& extra_env = {}) {
  std::vector<std::string> argv{exsched::testing::cli_path()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, scratch, extra_env);
}

inline std::vector<nlohmann::json> read_records(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

inline std::set<std::string> job_ids(const std::vector<nlohmann::json>& recs) {
  std::set<std::string> s;
  for (const auto& r : recs) s.insert(r.at("job").get<std::string>());
  return s;
}

/// Job ids of `exsched bench run SUITE --list` (column 2 of the listing).
inline std::set<std::string> listed_jobs(const std::string& listing) {
  std::set<std::string> s;
  std::istringstream in(listing);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string index, id;
    if (f >> index >> id) s.insert(id);
  }
  return s;
}

inline std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace exsched::bench_test
