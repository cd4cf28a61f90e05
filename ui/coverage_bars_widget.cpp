#include "ui/coverage_bars_widget.h"

#include <QGridLayout>

namespace uscal::ui {

namespace {

constexpr int kFillScale = 1000;
const char* kBarLacking =
    "QProgressBar { border: 1px solid #999; border-radius: 3px; background: #f4f4f4; }"
    "QProgressBar::chunk { background: #d9a400; }";
const char* kBarMet =
    "QProgressBar { border: 1px solid #999; border-radius: 3px; background: #f4f4f4; }"
    "QProgressBar::chunk { background: #2ea043; }";

// What each motion is, in the scanning room's words (the tooltips).
const char* MotionWords(LiveMotion motion) {
  switch (motion) {
    case LiveMotion::kTilt:
      return "tilt: rotation of the probe about the image's lateral axis";
    case LiveMotion::kRock:
      return "rock: rotation of the probe within the image plane";
    case LiveMotion::kTwist:
      return "twist: rotation of the probe about the beam axis";
    case LiveMotion::kDepth:
      return "depth: the range of depths in the image the features cover";
    case LiveMotion::kLateral:
      return "lateral: the range across the image the features cover";
  }
  return "";
}

}  // namespace

QString CoverageFigures(const MotionCoverageItem& item, bool measured) {
  const bool percent = item.unit == "%";
  const QString unit = percent ? "% of the image" : QString::fromStdString(item.unit);
  const QString value = measured ? QString::number(item.measured, 'f', percent ? 0 : 1) : "-";
  // A motion the phantom does not need (its minimum is 0 and calibrate's rule is met).
  if (item.needed <= 0) return QString("%1 %2, none needed").arg(value, unit);
  return QString("%1 of %2 %3").arg(value).arg(item.needed, 0, 'f', 0).arg(unit);
}

CoverageBarsWidget::CoverageBarsWidget(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setVerticalSpacing(1);
  grid->setColumnStretch(1, 1);
  for (int r = 0; r < kRows; ++r) {
    Row row;
    row.name = new QLabel(this);
    row.name->setObjectName(QString("liveCoverageName%1").arg(r));
    row.name->setMinimumWidth(48);
    row.bar = new QProgressBar(this);
    row.bar->setObjectName(QString("liveCoverageBar%1").arg(r));
    row.bar->setRange(0, kFillScale);
    row.bar->setTextVisible(false);
    row.bar->setFixedHeight(12);
    row.bar->setStyleSheet(kBarLacking);
    row.figures = new QLabel(this);
    row.figures->setObjectName(QString("liveCoverageFigures%1").arg(r));
    // Wide enough for "100.0 of 25 deg" and "100 of 75 % of the image  ok": no reflow.
    row.figures->setMinimumWidth(
        row.figures->fontMetrics().horizontalAdvance("100 of 75 % of the image  ok") + 4);
    grid->addWidget(row.name, r, 0);
    grid->addWidget(row.bar, r, 1);
    grid->addWidget(row.figures, r, 2);
    rows_.push_back(row);
  }
  SetCoverage({}, false);
}

void CoverageBarsWidget::SetCoverage(const std::vector<MotionCoverageItem>& items, bool measured) {
  for (int r = 0; r < kRows; ++r) {
    const Row& row = rows_[r];
    if (r >= static_cast<int>(items.size())) {
      row.name->setText("-");
      row.bar->setValue(0);
      row.figures->clear();
      continue;
    }
    const MotionCoverageItem& item = items[r];
    const bool met = measured && item.met();
    row.name->setText(QString::fromStdString(item.name));
    row.bar->setValue(measured ? static_cast<int>(item.fill() * kFillScale) : 0);
    // A new style sheet re-polishes the bar: set only when the colour changes.
    const char* style = met ? kBarMet : kBarLacking;
    if (row.bar->styleSheet() != style) row.bar->setStyleSheet(style);
    row.figures->setText(CoverageFigures(item, measured) + (met ? "  ok" : ""));
    const QString words = MotionWords(item.motion);
    for (QWidget* w : {static_cast<QWidget*>(row.name), static_cast<QWidget*>(row.bar),
                       static_cast<QWidget*>(row.figures)}) {
      w->setToolTip(words);
    }
  }
}

QString CoverageBarsWidget::RowText(int row) const {
  return rows_[row].name->text() + ": " + rows_[row].figures->text();
}

int CoverageBarsWidget::RowFill(int row) const { return rows_[row].bar->value(); }

}  // namespace uscal::ui
