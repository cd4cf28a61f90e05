#pragma once
// The live calibration's predicted precision against time (issue 20), as a Qt chart like the
// Results' residual plot: one point per solve (the predicted RMS error of the image corner,
// core/session/live_calibration_status.h), on a logarithmic millimetre axis because the
// first solves are centimetres off and the target is a fraction of a millimetre, with the
// target drawn as a dashed line. Solves that could not determine the calibration have no
// point. The widget only draws the status's history.
#include <QWidget>
#include <vector>

#include "core/session/live_calibration_status.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QLogValueAxis;
class QValueAxis;
QT_END_NAMESPACE

namespace uscal::ui {

class PrecisionChartWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PrecisionChartWidget(QWidget* parent = nullptr);

  void SetHistory(const std::vector<PrecisionSample>& history, double target_mm);
  // Points drawn (determined solves).
  int point_count() const;

 private:
  QChart* chart_;
  QChartView* view_;
  QLineSeries* precision_;
  QLineSeries* target_;
  QValueAxis* time_axis_;
  QLogValueAxis* mm_axis_;
};

}  // namespace uscal::ui
