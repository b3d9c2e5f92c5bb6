// Runs the aibo-sim executable for the host-only command-line tests and captures what it says.
// The including test binary defines AIBO_SIM_EXE (the executable) and AIBO_SIM_TEST_TMP (a
// folder of its own, so test binaries running in parallel never share capture files).
#ifndef AIBO_TESTS_HOST_SIM_CLI_RUNNER_H
#define AIBO_TESTS_HOST_SIM_CLI_RUNNER_H

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>

namespace aibo::test::cli {

struct Result {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `aibo-sim ARGS`, stdout and stderr captured; code is -1 when it did not exit normally.
inline Result run(const std::string& args) {
  const std::string tmp = AIBO_SIM_TEST_TMP;
  ::mkdir(tmp.c_str(), 0755);
  const std::string out = tmp + "/stdout.txt", err = tmp + "/stderr.txt";
  const std::string cmd = std::string(AIBO_SIM_EXE) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A bad input must exit non-zero with exactly one line on stderr that names the reason.
inline void expect_bad(const std::string& args, const std::string& reason) {
  const Result r = run(args);
  EXPECT_NE(r.code, 0) << args;
  EXPECT_EQ(line_count(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << args << "\n" << r.err;
}

}  // namespace aibo::test::cli

#endif
