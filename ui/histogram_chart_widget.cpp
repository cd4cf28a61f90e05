#include "ui/histogram_chart_widget.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace uscal::ui {

HistogramChartWidget::HistogramChartWidget(const EvaluationHistogram& histogram, QWidget* parent)
    : QWidget(parent) {
  const Histogram& h = histogram.histogram;
  total_ = h.total();
  chart_ = new QChart;
  chart_->setTitle(QString::fromStdString(histogram.measure));
  chart_->legend()->setAlignment(Qt::AlignBottom);
  // The bars as one step outline: vertical at every bin edge.
  auto* upper = new QLineSeries;
  upper->append(h.lo, 0);
  int64_t highest = 1;
  for (size_t i = 0; i < h.counts.size(); ++i) {
    const double left = h.lo + h.bin_width * static_cast<double>(i);
    const double count = static_cast<double>(h.counts[i]);
    upper->append(left, count);
    upper->append(left + h.bin_width, count);
    highest = std::max(highest, h.counts[i]);
  }
  upper->append(h.hi(), 0);
  auto* bars = new QAreaSeries(upper);
  bars->setName(QString::fromStdString(histogram.labels.y_axis));
  bars->setColor(QColor(70, 130, 200));
  bars->setBorderColor(QColor(30, 80, 150));
  chart_->addSeries(bars);
  auto* x_axis = new QValueAxis;
  x_axis->setTitleText(QString::fromStdString(histogram.labels.x_axis));
  x_axis->setRange(h.lo, h.hi());
  x_axis->applyNiceNumbers();
  auto* y_axis = new QValueAxis;
  y_axis->setTitleText(QString::fromStdString(histogram.labels.y_axis));
  y_axis->setRange(0, static_cast<double>(highest) * 1.1);
  y_axis->applyNiceNumbers();
  y_axis->setLabelFormat("%.0f");
  chart_->addAxis(x_axis, Qt::AlignBottom);
  chart_->addAxis(y_axis, Qt::AlignLeft);
  bars->attachAxis(x_axis);
  bars->attachAxis(y_axis);
  if (std::isfinite(histogram.marker)) {
    auto* marker = new QLineSeries;
    marker->setName(QString("%1 %2").arg(QString::fromStdString(histogram.marker_label))
                        .arg(histogram.marker, 0, 'f', 2));
    QPen pen(QColor(200, 60, 40));
    pen.setStyle(Qt::DashLine);
    pen.setWidth(2);
    marker->setPen(pen);
    marker->append(histogram.marker, 0);
    marker->append(histogram.marker, y_axis->max());
    chart_->addSeries(marker);
    marker->attachAxis(x_axis);
    marker->attachAxis(y_axis);
  }
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumHeight(300);
  auto* caption = new QLabel(QString::fromStdString(histogram.caption), this);
  caption->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  layout->addWidget(caption);
}

}  // namespace uscal::ui
