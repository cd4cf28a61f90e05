#include "core/evaluation/prager_reproduction.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace uscal {
namespace {

PragerReproductionOptions Small() {
  PragerReproductionOptions options;
  options.trials = 4;  // three-wire: 2
  options.seed = 7;
  return options;
}

TEST(PragerReproductionTest, CountsFollowThePaperLayout) {
  const PragerReproductionReport report = ReproducePrager1998(Small());
  ASSERT_EQ(report.phantoms.size(), 4u);
  const std::vector<std::string> names = {"Cross-wire", "Three-wire", "Single-wall", "Cambridge"};
  for (size_t i = 0; i < 4; ++i) {
    const PhantomReproduction& p = report.phantoms[i];
    EXPECT_EQ(p.name, names[i]);
    const int trials = i == 1 ? 2 : 4;
    EXPECT_EQ(p.trials, trials);
    ASSERT_EQ(p.calibrated, trials) << p.name;
    EXPECT_EQ(p.calibration_precision.count, trials * (trials - 1) / 2);  // Table 4: pairs
    EXPECT_EQ(p.reconstruction_precision.count, trials * 1176);          // Table 5: 49C2 each
    EXPECT_EQ(p.reconstruction_accuracy.count, trials * 640);            // Table 6: 10 x 64
    EXPECT_GT(p.rms_mm, 0);
    EXPECT_LE(p.scans_used, p.scans_total);
  }
  EXPECT_EQ(report.phantoms[0].paper.t4_mean, 1.47);  // the paper's figures are kept
  ASSERT_TRUE(report.sample_report.has_value());
  EXPECT_TRUE(report.sample_tables.calibration_residuals.has_value());
  EXPECT_TRUE(report.sample_tables.calibration_precision.has_value());
}

TEST(PragerReproductionTest, DeterministicForASeed) {
  const PragerReproductionReport a = ReproducePrager1998(Small());
  const PragerReproductionReport b = ReproducePrager1998(Small());
  nlohmann::json ja = a.ToJson(), jb = b.ToJson();
  ja.erase("seconds");
  jb.erase("seconds");
  EXPECT_EQ(ja, jb);
  PragerReproductionOptions other = Small();
  other.seed = 8;
  nlohmann::json jc = ReproducePrager1998(other).ToJson();
  jc.erase("seconds");
  EXPECT_NE(ja, jc);
}

TEST(PragerReproductionTest, TablesShowBothColumns) {
  const PragerReproductionReport report = ReproducePrager1998(Small());
  const std::string text = report.TablesText();
  for (const char* table : {"Table 3.", "Table 4.", "Table 5.", "Table 6."}) {
    EXPECT_NE(text.find(table), std::string::npos) << table;
  }
  EXPECT_NE(text.find("51 of 53"), std::string::npos);  // the paper's Table 3 cell
  const std::string md = report.Markdown();
  EXPECT_NE(md.find("| Mean (mm) | 1.47 / **"), std::string::npos) << md;
}

TEST(ReplaceGeneratedBlockTest, KeepsTheHandWrittenText) {
  const std::string first = ReplaceGeneratedBlock("", "tables v1\n");
  EXPECT_NE(first.find("tables v1"), std::string::npos);
  const std::string edited = first + "\n## Discussion\nwritten by hand\n";
  const std::string second = ReplaceGeneratedBlock(edited, "tables v2\n");
  EXPECT_EQ(second.find("tables v1"), std::string::npos);
  EXPECT_NE(second.find("tables v2"), std::string::npos);
  EXPECT_NE(second.find("written by hand"), std::string::npos);
  EXPECT_EQ(ReplaceGeneratedBlock(second, "tables v2\n"), second);  // idempotent
}

TEST(PragerReproductionTest, RejectsBadOptions) {
  PragerReproductionOptions options;
  options.trials = 1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  options = PragerReproductionOptions{};
  options.localisation.point_sigma_px = -1;
  EXPECT_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace uscal
