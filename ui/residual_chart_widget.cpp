#include "ui/residual_chart_widget.h"

#include <QChart>
#include <QChartView>
#include <QScatterSeries>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>

namespace uscal::ui {

ResidualChartWidget::ResidualChartWidget(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  chart_->setTitle("Residual per frame (mm)");
  inliers_ = new QScatterSeries;
  inliers_->setName("inlier");
  inliers_->setMarkerSize(7);
  inliers_->setColor(QColor(40, 120, 220));
  outliers_ = new QScatterSeries;
  outliers_->setName("outlier");
  outliers_->setMarkerSize(9);
  outliers_->setColor(QColor(220, 50, 50));
  chart_->addSeries(inliers_);
  chart_->addSeries(outliers_);
  auto* x_axis = new QValueAxis;
  x_axis->setTitleText("frame");
  x_axis->setLabelFormat("%d");
  auto* y_axis = new QValueAxis;
  y_axis->setTitleText("residual (mm)");
  chart_->addAxis(x_axis, Qt::AlignBottom);
  chart_->addAxis(y_axis, Qt::AlignLeft);
  for (QScatterSeries* s : {inliers_, outliers_}) {
    s->attachAxis(x_axis);
    s->attachAxis(y_axis);
  }
  view_ = new QChartView(chart_, this);
  view_->setObjectName("residualChart");
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumHeight(180);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
}

void ResidualChartWidget::SetResiduals(const std::vector<ObservationResidual>& residuals) {
  QList<QPointF> in, out;
  double max_frame = 1, max_residual = 0.1;
  for (const ObservationResidual& r : residuals) {
    (r.inlier ? in : out).append(QPointF(r.frame, r.residual_mm));
    max_frame = std::max(max_frame, static_cast<double>(r.frame));
    max_residual = std::max(max_residual, r.residual_mm);
  }
  inliers_->replace(in);
  outliers_->replace(out);
  const auto axes_x = chart_->axes(Qt::Horizontal);
  const auto axes_y = chart_->axes(Qt::Vertical);
  axes_x.front()->setRange(0, max_frame);
  axes_y.front()->setRange(0, max_residual * 1.1);
}

int ResidualChartWidget::point_count() const { return inliers_->count() + outliers_->count(); }

}  // namespace uscal::ui
