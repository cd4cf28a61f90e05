// The progress line's text (app/cli/progress_line.h): counts, rate, time left. Whether it is
// drawn at all (a terminal, not a pipe) is tested on the programs (progress_terminal_test).
#include "app/cli/progress_line.h"

#include <gtest/gtest.h>

#include <vector>

namespace uscal::cli {
namespace {

struct FormatCase {
  const char* what;
  JobProgress progress;
  const char* unit;
  int64_t done_in_stage;
  double seconds_in_stage;
  const char* expected;
};

TEST(ProgressLineTest, Format) {
  const std::vector<FormatCase> cases = {
      // 1000 of 4000 in 2 s: 500 frames/s, 3000 left take 6 s.
      {"counts, rate, time left", {"detecting lines", 1000, 4000}, "frames", 1000, 2.0,
       "detecting lines: 1000/4000 frames, 500 frames/s, 0:06 left"},
      // 300 were done before this stage: the rate is of the 100 done in it.
      {"the rate of the stage", {"refining", 400, 1000}, "frames", 100, 4.0,
       "refining: 400/1000 frames, 25.0 frames/s, 0:24 left"},
      {"hours", {"calibrating cambridge", 1, 4000}, "calibrations", 1, 1.0,
       "calibrating cambridge: 1/4000 calibrations, 1.0 calibrations/s, 1:06:39 left"},
      {"no rate in the first fifth of a second", {"rendering B-scans", 3, 200}, "frames", 3, 0.05,
       "rendering B-scans: 3/200 frames"},
      {"no rate before the first count", {"rendering B-scans", 0, 200}, "frames", 0, 5.0,
       "rendering B-scans: 0/200 frames"},
      {"unknown total: no time left", {"recording", 120, 0}, "frames", 120, 4.0,
       "recording: 120 frames, 30.0 frames/s"},
      {"the time taken at the end", {"detecting lines", 4000, 4000}, "frames", 4000, 75.0,
       "detecting lines: 4000/4000 frames, 53.3 frames/s, done in 1:15"},
      {"bare counts", {"reading the calibrations", 2, 10}, "", 2, 1.0,
       "reading the calibrations: 2/10, 2.0/s, 0:04 left"},
  };
  for (const FormatCase& c : cases) {
    EXPECT_EQ(ProgressLine::Format(c.progress, c.unit, c.done_in_stage, c.seconds_in_stage),
              c.expected)
        << c.what;
  }
}

}  // namespace
}  // namespace uscal::cli
