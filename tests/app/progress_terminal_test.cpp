// The progress line of long jobs (docs/cli.md) on a pseudo-terminal, and its absence in a
// pipe and with --quiet: the programs themselves, run as a user runs them.
#include <gtest/gtest.h>

#include <regex>

#include "tests/app/app_test_support.h"

namespace uscal::testing {
namespace {

// "\r<stage>: <done>/<total> frames" as drawn in place.
bool ShowsProgress(const std::string& shown, const std::string& stage, int total) {
  return std::regex_search(shown, std::regex("\r" + stage + ": [0-9]+/" + std::to_string(total) +
                                             " frames"));
}

TEST(ProgressTerminalTest, SimulateDrawsALineOnATerminalOnly) {
  const std::string dir = TempDir("ProgressSimulate");
  const std::string simulate =
      UscalPath() + " simulate --phantom cambridge --frames 60 --out " + dir + "/s.igs.mha";
  const CliRun terminal = RunOnTerminal(simulate);
  ASSERT_EQ(terminal.exit_code, 0) << terminal.out;
  EXPECT_TRUE(ShowsProgress(terminal.out, "rendering B-scans", 60)) << terminal.out;
  // The last drawing is the whole count, and the line is ended before the summary.
  EXPECT_TRUE(std::regex_search(terminal.out, std::regex("rendering B-scans: 60/60 frames[^\r\n]*"
                                                         "\033\\[K\r?\n")))
      << terminal.out;
  EXPECT_NE(terminal.out.find("wrote " + dir + "/s.igs.mha"), std::string::npos) << terminal.out;

  const CliRun quiet = RunOnTerminal(simulate + " --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("rendering B-scans"), std::string::npos) << quiet.out;
  EXPECT_EQ(quiet.out.find('\r' + std::string("r")), std::string::npos) << quiet.out;

  const CliRun pipe = RunShell(dir, simulate);
  ASSERT_EQ(pipe.exit_code, 0) << pipe.err;
  EXPECT_EQ(pipe.err.find("rendering B-scans"), std::string::npos) << pipe.err;
  EXPECT_EQ((pipe.out + pipe.err).find('\r'), std::string::npos);
  // stderr a terminal but stdout a pipe: still quiet (a log being written).
  const CliRun half = RunOnTerminal(simulate + " | cat");
  ASSERT_EQ(half.exit_code, 0) << half.out;
  EXPECT_EQ(half.out.find("rendering B-scans"), std::string::npos) << half.out;
}

TEST(ProgressTerminalTest, DetectLinesDrawsItsLineToo) {
  const std::string dir = TempDir("ProgressDetectLines");
  const std::string scan = SimulatedPlaneScan(dir, 60);
  const CliRun terminal = RunOnTerminal(UscalPath() + " detect-lines " + scan +
                                        " --roi 64,48,512,384 --threads 1 --out " + dir + "/l.csv");
  ASSERT_EQ(terminal.exit_code, 0) << terminal.out;
  EXPECT_TRUE(ShowsProgress(terminal.out, "detecting lines", 60)) << terminal.out;
  EXPECT_NE(terminal.out.find("detecting lines: 60/60 frames"), std::string::npos) << terminal.out;
}

}  // namespace
}  // namespace uscal::testing
