#pragma once
// The running calibration's residuals, one row per annotated point (issue 8): frame, wire,
// residual (mm), image position; sortable by any column (numbers sort as numbers), a
// double-click or "Worst" jumps to the frame, so a wrong click is found at once.
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QWidget>

#include "core/session/calibration_session_component.h"

namespace uscal::ui {

class ResidualListWidget : public QWidget {
  Q_OBJECT
 public:
  explicit ResidualListWidget(QWidget* parent = nullptr);

  void SetRunningCalibration(const RunningCalibration& running);
  QTableWidget* table() { return table_; }
  // The frame of the largest residual (-1 without residuals).
  int WorstFrame() const;
  // The frame of the table's row `row` as shown (sorted).
  int FrameOfRow(int row) const;

 signals:
  void frameSelected(int frame);

 private:
  QLabel* status_;
  QTableWidget* table_;
  QPushButton* worst_;
  std::vector<PointResidual> residuals_;
};

}  // namespace uscal::ui
