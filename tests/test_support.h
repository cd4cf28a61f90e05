#pragma once
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

namespace uscal::testing {

// Absolute path of a file in ../shared/data (next to the clone), "" if the folder is absent.
std::string SharedDataPath(const std::string& name);

// The built `uscal ARGUMENTS` run as a user runs it (stdin closed), its output captured in
// files of `dir`.
struct CliRun {
  int exit_code = -1;
  std::string out, err;
};
CliRun RunUscal(const std::string& dir, const std::string& arguments);
// Any shell `command`, the same way: neither stdout nor stderr is a terminal.
CliRun RunShell(const std::string& dir, const std::string& command);

// A fresh empty folder under the build tree for one test's output files, one per process
// because ctest runs tests in parallel.
std::string TempDir(const std::string& test_name);

// Max absolute difference of two matrices of the same shape.
template <typename A, typename B>
double MaxAbsDiff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace uscal::testing

// Skips the test with a clear message when ../shared/data/NAME is not there (a user's clone).
#define USCAL_REQUIRE_SHARED_DATA(path_var, name)                                          \
  const std::string path_var = ::uscal::testing::SharedDataPath(name);                     \
  if (path_var.empty()) {                                                                  \
    GTEST_SKIP() << "../shared/data/" << name << " is absent: this test needs the shared " \
                 << "recordings beside the clone";                                         \
  }

#define EXPECT_MATRIX_NEAR(a, b, tol) \
  EXPECT_LE(::uscal::testing::MaxAbsDiff((a), (b)), (tol)) << "a=\n" << (a) << "\nb=\n" << (b)
