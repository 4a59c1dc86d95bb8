#pragma once
// Runs a command-line program from a test: stdout captured, stderr captured through a file, exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rocket::test {

struct CliRun {
  int exit_code = -1;  // -1: did not exit normally (or could not start)
  std::string out;     // stdout
  std::string err;     // stderr
};

// `program args` through the shell. stderr goes to one file per test and call under capture_dir
// (CTest runs the test cases in parallel processes).
inline CliRun run_cli(const std::string& program, const std::string& args, const std::filesystem::path& capture_dir) {
  static int calls = 0;
  std::filesystem::create_directories(capture_dir);
  const std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path err_file = capture_dir / (test + "_" + std::to_string(calls++) + ".stderr");
  const std::string cmd = program + " " + args + " 2>" + err_file.string();
  CliRun run;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "popen failed: " << cmd;
    return run;
  }
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) run.out.append(buf, n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  run.err = ss.str();
  return run;
}

}  // namespace rocket::test
