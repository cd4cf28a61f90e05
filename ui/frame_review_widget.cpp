#include "ui/frame_review_widget.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

namespace uscal::ui {

FrameReviewWidget::FrameReviewWidget(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  table_ = new QTableWidget(0, 5, this);
  table_->setObjectName("frameReviewTable");
  table_->setHorizontalHeaderLabels({"frame", "verdict", "why", "consensus / m", "by hand"});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  toggle_ = new QPushButton("Accept / reject frame", this);
  toggle_->setObjectName("toggleFrameButton");
  counts_ = new QLabel(this);
  counts_->setObjectName("reviewCounts");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(counts_, 1);
  buttons->addWidget(toggle_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_);
  layout->addLayout(buttons);

  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (row >= 0) emit frameSelected(row);
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this] { ToggleSelected(); });
  connect(toggle_, &QPushButton::clicked, this, &FrameReviewWidget::ToggleSelected);
  connect(controller_, &SessionController::documentChanged, this, &FrameReviewWidget::Refresh);
  connect(controller_, &SessionController::stateChanged, this, &FrameReviewWidget::Refresh);
  Refresh();
}

void FrameReviewWidget::Refresh() {
  const SessionDocument& d = controller_->session().document();
  const QSignalBlocker block(table_);
  const int selected = table_->currentRow();
  table_->setRowCount(static_cast<int>(d.lines.size()));
  for (int row = 0; row < static_cast<int>(d.lines.size()); ++row) {
    const LineRecord& r = d.lines[row];
    const bool accepted = d.FrameAccepted(r);
    const bool by_hand = d.accepted_by_hand.count(r.frame) != 0;
    const QStringList cells = {QString::number(r.frame), accepted ? "accepted" : "rejected",
                               QString::fromStdString(r.reason),
                               QString("%1 / %2").arg(r.consensus).arg(r.m), by_hand ? "yes" : ""};
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      item->setForeground(accepted ? QColor(20, 130, 40) : QColor(190, 40, 40));
      table_->setItem(row, col, item);
    }
  }
  if (selected >= 0 && selected < table_->rowCount()) table_->setCurrentCell(selected, 0);
  toggle_->setEnabled(controller_->Accepts(SessionInput::kRequestToggleFrame) &&
                      table_->rowCount() > 0);
  counts_->setText(d.lines.empty() ? "No lines detected yet."
                                   : QString("%1 of %2 frames accepted")
                                         .arg(d.AcceptedFrameCount())
                                         .arg(d.lines.size()));
}

void FrameReviewWidget::ToggleSelected() {
  const int row = table_->currentRow();
  if (row < 0) return;
  controller_->session().plane().RequestToggleFrame(row);
}

}  // namespace uscal::ui
