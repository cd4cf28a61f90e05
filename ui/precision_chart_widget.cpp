#include "ui/precision_chart_widget.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPen>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace uscal::ui {

namespace {

// The axis spans whole decades around the points and the target: 0.1 to 10 mm at least.
double DecadeBelow(double mm) { return std::pow(10.0, std::floor(std::log10(mm))); }
double DecadeAbove(double mm) { return std::pow(10.0, std::ceil(std::log10(mm))); }

}  // namespace

PrecisionChartWidget::PrecisionChartWidget(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  // The title names both lines: the legend's room goes to the plot.
  chart_->setTitle(
      "Predicted precision of the image corner (mm) against time (s); dashed: "
      "the target");
  chart_->legend()->hide();
  QFont title = chart_->titleFont();
  title.setPointSizeF(title.pointSizeF() * 0.9);
  chart_->setTitleFont(title);
  chart_->setMargins(QMargins(2, 2, 2, 2));
  precision_ = new QLineSeries;
  precision_->setName("predicted (mm)");
  precision_->setPointsVisible(true);
  precision_->setPen(QPen(QColor(40, 120, 220), 2));
  target_ = new QLineSeries;
  target_->setName("target");
  QPen dashed(QColor(46, 160, 67), 1.5);
  dashed.setStyle(Qt::DashLine);
  target_->setPen(dashed);
  chart_->addSeries(precision_);
  chart_->addSeries(target_);
  time_axis_ = new QValueAxis;
  time_axis_->setLabelFormat("%.0f");
  mm_axis_ = new QLogValueAxis;
  mm_axis_->setBase(10);
  mm_axis_->setLabelFormat("%g");
  chart_->addAxis(time_axis_, Qt::AlignBottom);
  chart_->addAxis(mm_axis_, Qt::AlignLeft);
  for (QLineSeries* s : {precision_, target_}) {
    s->attachAxis(time_axis_);
    s->attachAxis(mm_axis_);
  }
  view_ = new QChartView(chart_, this);
  view_->setObjectName("livePrecisionChart");
  view_->setRenderHint(QPainter::Antialiasing);
  // The axes have no titles (the chart's title names them): their room goes to the plot.
  view_->setMinimumHeight(170);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  SetHistory({}, 0.5);
}

void PrecisionChartWidget::SetHistory(const std::vector<PrecisionSample>& history,
                                      double target_mm) {
  QList<QPointF> points;
  double end_s = 10, low = target_mm, high = target_mm;
  for (const PrecisionSample& sample : history) {
    end_s = std::max(end_s, sample.time_s);
    if (!sample.determined || sample.precision_mm <= 0) continue;
    points.append(QPointF(sample.time_s, sample.precision_mm));
    low = std::min(low, sample.precision_mm);
    high = std::max(high, sample.precision_mm);
  }
  precision_->replace(points);
  target_->replace({QPointF(0, target_mm), QPointF(end_s, target_mm)});
  time_axis_->setRange(0, end_s);
  time_axis_->applyNiceNumbers();
  mm_axis_->setRange(std::min(0.1, DecadeBelow(low)), std::max(10.0, DecadeAbove(high)));
}

int PrecisionChartWidget::point_count() const { return precision_->count(); }

}  // namespace uscal::ui
