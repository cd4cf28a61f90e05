#include "app/studio_demo/live_bench.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <algorithm>
#include <cstdio>
#include <exception>

#include "app/studio_demo/window_parts.h"
#include "core/io/sequence_metafile.h"
#include "ui/image_view.h"
#include "ui/live_calibration_panel.h"
#include "ui/live_source_form.h"
#include "ui/live_view_widget.h"

namespace uscal::ui {

namespace {

constexpr int kTickMs = 5;

void PrintFigure(const char* key, double value, const char* unit) {
  std::printf("%s: %.6g %s\n", key, value, unit);
  std::fflush(stdout);
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / static_cast<double>(values.size());
}

double Max(const std::vector<double>& values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

}  // namespace

bool LiveBenchOptions::IsValid(QString* why) const {
  const std::optional<Phantom> parsed = ParsePhantom(phantom.toStdString());
  if (!parsed || (*parsed != Phantom::kCambridge && *parsed != Phantom::kSingleWall)) {
    *why = "--bench-phantom: '" + phantom + "' is not cambridge or single-wall";
  } else if (!(seconds >= 1 && seconds <= 600)) {
    *why = "--bench-seconds: give 1 to 600 seconds";
  } else if (!(frame_rate >= 1 && frame_rate <= 120)) {
    *why = "--bench-frame-rate: give 1 to 120 frames/s";
  } else if (width < 64 || height < 64 || width > 4096 || height > 4096) {
    *why = "--bench-size: give WxH, each 64 to 4096 pixels";
  } else {
    return true;
  }
  return false;
}

LiveBench::LiveBench(MainWindow* window, LiveBenchOptions options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {
  recording_ = folder_.filePath("bench-live.igs.mha");
  ticker_.setTimerType(Qt::PreciseTimer);
  ticker_.setInterval(kTickMs);
  connect(&ticker_, &QTimer::timeout, this, &LiveBench::OnTick);
}

void LiveBench::Start() {
  clock_.start();
  window_->ShowTab(MainWindow::Tab::kLive);
  WindowPart<QTabWidget>(window_, "liveDetailTabs")->setCurrentIndex(1);
  auto* live_view = WindowPart<LiveViewWidget>(window_, "liveView");
  view_ = live_view->image_view();
  LiveSourceForm* source = live_view->source_form();
  source->SetKind(LiveSourceKind::kSimulated);
  SimulationOptions simulation;
  simulation.frames = static_cast<int>(options_.seconds * options_.frame_rate);
  simulation.frame_rate_hz = options_.frame_rate;
  simulation.width = options_.width;
  simulation.height = options_.height;
  source->SetSimulation(simulation);
  WindowPart<QLineEdit>(window_, "liveSourceAddress")->setText(options_.phantom);
  WindowPart<QComboBox>(window_, "liveProtocol")->setCurrentText("paper");
  WindowPart<QDoubleSpinBox>(window_, "liveSpeed")->setValue(1);
  WindowPart<QLineEdit>(window_, "liveRecordingPath")->setText(recording_);
  WindowPart<LiveCalibrationPanel>(window_, "liveCalibrationPanel")
      ->SetPhantom(*ParsePhantom(options_.phantom.toStdString()));

  LiveController* live = window_->live_controller();
  LiveCalibrationController* calibration = window_->live_calibration_controller();
  connect(live, &LiveController::errorOccurred, this, &LiveBench::Fail);
  connect(live, &LiveController::stateChanged, this, [this, calibration](AcquisitionState state) {
    if (state == AcquisitionState::kConnectionFailed) {
      return Fail(QString::fromStdString(window_->live_controller()->stats().failure));
    }
    // Connected: live-calibrate, as the button does (once).
    auto* start = WindowPart<QPushButton>(window_, "liveCalibrateButton");
    if (state == AcquisitionState::kConnected && start->isEnabled() &&
        calibration->state() == LiveState::kIdle) {
      start->click();
    }
  });
  connect(live, &LiveController::recordingFrame, this, &LiveBench::OnRecordingFrame);
  connect(live, &LiveController::recordingFinished, this, &LiveBench::OnRecordingEnd);
  connect(calibration, &LiveCalibrationController::frameSegmented, this, [this, calibration] {
    last_segmented_s_ = Now();
    const long long index = calibration->segmented()->index;
    if (index >= 0 && index < static_cast<long long>(arrival_s_.size())) {
      segmentation_latency_s_.push_back(last_segmented_s_ - arrival_s_[index]);
    }
  });
  connect(calibration, &LiveCalibrationController::statusChanged, this, [this, calibration] {
    if (calibration->status().solves_done > static_cast<int>(solve_latency_s_.size())) {
      solve_latency_s_.push_back(calibration->status().latency_s);
    }
  });
  connect(calibration, &LiveCalibrationController::stateChanged, this, [this](LiveState state) {
    if (state == LiveState::kStopped) Report();
  });
  std::fprintf(stderr, "uscal-studio: bench live: %s, %d x %d at %g frames/s for %g s\n",
               qPrintable(options_.phantom), options_.width, options_.height,
               options_.frame_rate, options_.seconds);
  WindowPart<QPushButton>(window_, "liveConnectButton")->click();
}

void LiveBench::OnRecordingFrame() {
  const double now = Now();
  if (arrival_s_.empty()) {
    painted_at_start_ = view_->new_images_painted();
    last_tick_s_ = now;
    ticker_.start();
  }
  arrival_s_.push_back(now);
}

void LiveBench::OnRecordingEnd() {
  if (recording_end_s_ >= 0) return;
  recording_end_s_ = Now();
  painted_at_end_ = view_->new_images_painted();
  ticker_.stop();
}

void LiveBench::OnTick() {
  const double now = Now();
  if (last_tick_s_ >= 0) longest_stall_s_ = std::max(longest_stall_s_, now - last_tick_s_);
  last_tick_s_ = now;
}

void LiveBench::Fail(const QString& message) {
  if (done_) return;
  done_ = true;
  std::fprintf(stderr, "uscal-studio: bench live: %s\n", qPrintable(message));
  emit finished(2);
}

void LiveBench::Report() {
  if (done_) return;
  done_ = true;
  // The Live tab's own reply to the recording's end may stop the calibration before this
  // object hears of the end.
  OnRecordingEnd();
  const LiveCalibrationStatus& status = window_->live_calibration_controller()->status();
  long long recorded = 0;
  try {
    recorded = static_cast<long long>(
        ReadSequenceMetafileWithoutPixels(recording_.toStdString()).frames.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uscal-studio: bench live: the recording: %s\n", e.what());
  }
  const double first = arrival_s_.empty() ? 0 : arrival_s_.front();
  const double recording_s = recording_end_s_ > first ? recording_end_s_ - first : 0;
  const double segmented_s = last_segmented_s_ > first ? last_segmented_s_ - first : 0;
  const long long shown = painted_at_end_ - painted_at_start_;
  const QSize size = view_->size();
  PrintFigure("image_width", options_.width, "pixels");
  PrintFigure("image_height", options_.height, "pixels");
  PrintFigure("source_frame_rate", options_.frame_rate, "frames/s");
  PrintFigure("view_width", size.width(), "pixels");
  PrintFigure("view_height", size.height(), "pixels");
  PrintFigure("frames_arrived", static_cast<double>(arrival_s_.size()), "frames");
  PrintFigure("frames_recorded", static_cast<double>(recorded), "frames");
  PrintFigure("frames_observed", static_cast<double>(status.frames_segmented), "frames");
  PrintFigure("frames_lost", static_cast<double>(recorded - status.frames_segmented), "frames");
  PrintFigure("frames_dropped_by_acquisition",
              static_cast<double>(window_->live_controller()->stats().frames_dropped), "frames");
  PrintFigure("recording_duration", recording_s, "s");
  PrintFigure("frames_shown", static_cast<double>(shown), "frames");
  PrintFigure("frames_shown_per_s", recording_s > 0 ? shown / recording_s : 0, "frames/s");
  PrintFigure("frames_processed_per_s", segmented_s > 0 ? status.frames_segmented / segmented_s : 0,
              "frames/s");
  PrintFigure("solves", status.solves_done, "");
  PrintFigure("solves_per_s", segmented_s > 0 ? status.solves_done / segmented_s : 0,
              "solves/s");
  PrintFigure("segmentation_latency_mean", 1000 * Mean(segmentation_latency_s_), "ms");
  PrintFigure("segmentation_latency_max", 1000 * Max(segmentation_latency_s_), "ms");
  PrintFigure("solve_latency_mean", 1000 * Mean(solve_latency_s_), "ms");
  PrintFigure("solve_latency_max", 1000 * Max(solve_latency_s_), "ms");
  PrintFigure("gui_longest_stall", 1000 * longest_stall_s_, "ms");
  PrintFigure("final_precision", status.precision_mm.value_or(0), "mm");
  PrintFigure("final_condition", status.scaled_condition, "");
  emit finished(0);
}

}  // namespace uscal::ui
