#pragma once
// One evaluation histogram (core/evaluation/evaluation_histograms.h) as a Qt chart: the bars
// as a filled step outline over a numeric axis, and the marker (the mean, or Yaniv 2011's
// median) as a dashed vertical line. The bins are the report's; the widget only draws them.
#include <QWidget>

#include "core/evaluation/evaluation_histograms.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
QT_END_NAMESPACE

namespace uscal::ui {

class HistogramChartWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramChartWidget(const EvaluationHistogram& histogram, QWidget* parent = nullptr);
  int64_t total() const { return total_; }

 private:
  QChart* chart_;
  QChartView* view_;
  int64_t total_ = 0;
};

}  // namespace uscal::ui
