#include "ui/residual_list_widget.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace uscal::ui {

namespace {

enum Column { kFrame, kLabel, kResidual, kU, kV, kInlier, kColumnCount };

QTableWidgetItem* NumberItem(double value, int decimals) {
  auto* item = new QTableWidgetItem;
  // DisplayRole as a number: the table sorts it numerically, shown rounded.
  item->setData(Qt::DisplayRole, decimals == 0 ? QVariant(static_cast<int>(value))
                                               : QVariant(std::round(value * std::pow(10, decimals)) /
                                                          std::pow(10, decimals)));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

ResidualListWidget::ResidualListWidget(QWidget* parent) : QWidget(parent) {
  status_ = new QLabel("No running calibration yet.", this);
  status_->setObjectName("runningCalibrationStatus");
  status_->setWordWrap(true);
  worst_ = new QPushButton("Worst", this);
  worst_->setObjectName("worstResidualButton");
  worst_->setToolTip("Go to the frame with the largest residual");
  table_ = new QTableWidget(0, kColumnCount, this);
  table_->setObjectName("residualTable");
  table_->setHorizontalHeaderLabels({"frame", "wire", "residual (mm)", "u (px)", "v (px)", "inlier"});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setSortingEnabled(true);
  auto* top = new QHBoxLayout;
  top->addWidget(status_, 1);
  top->addWidget(worst_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(table_, 1);
  connect(worst_, &QPushButton::clicked, this, [this] {
    if (WorstFrame() >= 0) emit frameSelected(WorstFrame());
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this,
          [this](int row, int) { emit frameSelected(FrameOfRow(row)); });
}

void ResidualListWidget::SetRunningCalibration(const RunningCalibration& running) {
  residuals_ = running.residuals;
  status_->setText(QString::fromStdString(running.status));
  worst_->setEnabled(!residuals_.empty());
  const int sort_column = table_->horizontalHeader()->sortIndicatorSection();
  const Qt::SortOrder order = table_->horizontalHeader()->sortIndicatorOrder();
  table_->setSortingEnabled(false);  // filling a sorted table reorders rows under our feet
  // Sized once when filled: resizing to the contents on every item costs the square of the
  // rows (an N-wire recording has 1,710 dots).
  QHeaderView* header = table_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Interactive);
  table_->setUpdatesEnabled(false);
  table_->setRowCount(static_cast<int>(residuals_.size()));
  const double stands_out = running.stands_out_above_mm();
  for (int row = 0; row < static_cast<int>(residuals_.size()); ++row) {
    const PointResidual& r = residuals_[row];
    table_->setItem(row, kFrame, NumberItem(r.frame, 0));
    table_->setItem(row, kLabel, new QTableWidgetItem(QString::fromStdString(r.label)));
    QTableWidgetItem* residual = NumberItem(r.residual_mm, 3);
    if (stands_out > 0 && r.residual_mm > stands_out) residual->setForeground(QColor(200, 30, 30));
    table_->setItem(row, kResidual, residual);
    table_->setItem(row, kU, NumberItem(r.u, 2));
    table_->setItem(row, kV, NumberItem(r.v, 2));
    table_->setItem(row, kInlier, new QTableWidgetItem(r.inlier ? "yes" : "no"));
  }
  table_->setSortingEnabled(true);
  table_->sortByColumn(sort_column, order);
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setUpdatesEnabled(true);
}

int ResidualListWidget::WorstFrame() const {
  const auto worst = std::max_element(residuals_.begin(), residuals_.end(),
                                      [](const PointResidual& a, const PointResidual& b) {
                                        return a.residual_mm < b.residual_mm;
                                      });
  return worst == residuals_.end() ? -1 : worst->frame;
}

int ResidualListWidget::FrameOfRow(int row) const {
  const QTableWidgetItem* item = table_->item(row, kFrame);
  return item ? item->data(Qt::DisplayRole).toInt() : -1;
}

}  // namespace uscal::ui
