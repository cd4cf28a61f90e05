#pragma once
// The live calibration's coverage panel (issue 20): one bar per motion the identifiability
// analysis names (tilt, rock, twist, depth, lateral), filled to measured / needed and
// labelled "12.4 of 20 deg", green once the need is met. The rows exist from the start, so
// the panel does not move when the first solve arrives (issue 18); the widget only draws
// the status's items (core/session/live_coverage.h).
#include <QLabel>
#include <QProgressBar>
#include <QWidget>
#include <vector>

#include "core/session/live_coverage.h"

namespace uscal::ui {

class CoverageBarsWidget : public QWidget {
  Q_OBJECT
 public:
  explicit CoverageBarsWidget(QWidget* parent = nullptr);

  // One item per row, in LiveMotion order. `measured` false: the needs alone, before the
  // first solve (the bars empty, "- of 20 deg"); no items: the rows cleared.
  void SetCoverage(const std::vector<MotionCoverageItem>& items, bool measured);
  // "tilt: 12.4 of 20 deg" per row, for tests and the log.
  QString RowText(int row) const;
  // The bar's fill in thousandths (0 to 1000).
  int RowFill(int row) const;
  static constexpr int kRows = 5;

 private:
  struct Row {
    QLabel* name;
    QProgressBar* bar;
    QLabel* figures;
  };
  std::vector<Row> rows_;
};

// "12.4 of 20 deg", "38 of 30 % of the image"; "- of 20 deg" when not measured.
QString CoverageFigures(const MotionCoverageItem& item, bool measured);

}  // namespace uscal::ui
