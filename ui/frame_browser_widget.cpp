#include "ui/frame_browser_widget.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

namespace uscal::ui {

namespace {

QString PoseText(const TrackedFrame& frame) {
  const FrameTransform* pose = frame.FindTransform(kTrackerFromProbe);
  QString text = QString::fromStdString(kTrackerFromProbe.TargetFromSource()) + " (" +
                 QString::fromStdString(kTrackerFromProbe.PlusName()) + "), mm: ";
  if (pose == nullptr) return text + "absent";
  if (!pose->ok()) text += "INVALID ";
  QStringList rows;
  for (int r = 0; r < 3; ++r) {
    QStringList row;
    for (int c = 0; c < 4; ++c) row << QString::number(pose->matrix(r, c), 'f', c == 3 ? 2 : 4);
    rows << "[" + row.join(" ") + "]";
  }
  return text + rows.join(" ");
}

}  // namespace

FrameBrowserWidget::FrameBrowserWidget(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("frameSlider");
  frame_box_ = new QSpinBox(this);
  frame_box_->setObjectName("frameNumber");
  play_ = new QPushButton("Play", this);
  play_->setObjectName("playButton");
  status_ = new QLabel(this);
  status_->setObjectName("frameStatus");
  pose_ = new QLabel(this);
  pose_->setObjectName("framePose");
  pose_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pose_->setWordWrap(true);
  QFont mono("monospace");
  mono.setStyleHint(QFont::Monospace);
  pose_->setFont(mono);

  auto* controls = new QHBoxLayout;
  controls->addWidget(play_);
  controls->addWidget(slider_, 1);
  controls->addWidget(new QLabel("frame", this));
  controls->addWidget(frame_box_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(controls);
  layout->addWidget(status_);
  layout->addWidget(pose_);

  connect(slider_, &QSlider::valueChanged, this, &FrameBrowserWidget::ShowFrame);
  connect(frame_box_, qOverload<int>(&QSpinBox::valueChanged), slider_, &QSlider::setValue);
  connect(play_, &QPushButton::clicked, this, &FrameBrowserWidget::TogglePlay);
  connect(&play_timer_, &QTimer::timeout, this, [this] {
    slider_->setValue((slider_->value() + 1) % std::max(1, frame_count_));
  });
  connect(controller_, &SessionController::documentChanged, this, &FrameBrowserWidget::Refresh);
  connect(controller_, &SessionController::stateChanged, this, &FrameBrowserWidget::Refresh);
  Refresh();
}

void FrameBrowserWidget::SetCurrentFrame(int frame) { slider_->setValue(frame); }

void FrameBrowserWidget::Refresh() {
  const int count = controller_->session().frame_count();
  if (count != frame_count_) {
    frame_count_ = count;
    const QSignalBlocker block(frame_box_);
    slider_->setRange(0, std::max(0, count - 1));
    frame_box_->setRange(0, std::max(0, count - 1));
    setEnabled(count > 0);
    if (count == 0) play_timer_.stop();
  }
  ShowFrame(slider_->value());
}

void FrameBrowserWidget::ShowFrame(int frame) {
  {
    const QSignalBlocker block(frame_box_);
    frame_box_->setValue(frame);
  }
  const auto sequence = controller_->session().sequence();
  if (!sequence || frame >= static_cast<int>(sequence->frames.size())) {
    status_->setText("No data loaded.");
    pose_->clear();
    emit currentFrameChanged(frame);
    return;
  }
  const TrackedFrame& f = sequence->frames[frame];
  QString status = QString("Frame %1 of %2, t = %3 s, image %4")
                       .arg(frame)
                       .arg(sequence->frames.size())
                       .arg(f.timestamp, 0, 'f', 3)
                       .arg(f.image_ok ? "OK" : "INVALID");
  const SessionDocument& document = controller_->session().document();
  if (frame < static_cast<int>(document.lines.size())) {
    const LineRecord& record = document.lines[frame];
    const bool accepted = document.FrameAccepted(record);
    status += QString(", line %1").arg(accepted ? "accepted" : "rejected");
    if (document.accepted_by_hand.count(frame) != 0) {
      status += " by hand";
    } else if (!record.reason.empty()) {
      status += " (" + QString::fromStdString(record.reason) + ")";
    }
  }
  status_->setText(status);
  pose_->setText(PoseText(f));
  emit currentFrameChanged(frame);
}

void FrameBrowserWidget::TogglePlay() {
  if (play_timer_.isActive()) {
    play_timer_.stop();
    play_->setText("Play");
    return;
  }
  // The recording's own frame interval, from its timestamps (10 frames/s if unknown).
  int interval_ms = 100;
  const auto sequence = controller_->session().sequence();
  if (sequence && sequence->frames.size() > 1) {
    const double span = sequence->frames.back().timestamp - sequence->frames.front().timestamp;
    const double per_frame = span / (sequence->frames.size() - 1);
    if (per_frame > 0.005 && per_frame < 2) interval_ms = static_cast<int>(per_frame * 1000);
  }
  play_timer_.start(interval_ms);
  play_->setText("Pause");
}

}  // namespace uscal::ui
