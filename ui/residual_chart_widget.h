#pragma once
// Residual of every observation against its frame (Qt Charts): inliers and outliers in two
// colours, so a bad frame stands out and the RMS has a picture.
#include <QWidget>
#include <vector>

#include "core/calibration/calibration_report.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QScatterSeries;
QT_END_NAMESPACE

namespace uscal::ui {

class ResidualChartWidget : public QWidget {
  Q_OBJECT
 public:
  explicit ResidualChartWidget(QWidget* parent = nullptr);
  void SetResiduals(const std::vector<ObservationResidual>& residuals);
  int point_count() const;

 private:
  QChart* chart_;
  QChartView* view_;
  QScatterSeries* inliers_;
  QScatterSeries* outliers_;
};

}  // namespace uscal::ui
