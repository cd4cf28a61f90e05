#include "core/session/live_calibration_component.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>
#include <utility>
#include <vector>

#include "core/calibration/calibration_data.h"
#include "core/io/lines_csv_appender.h"
#include "core/segmentation/line_detector.h"
#include "core/session/roi_shape.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

using S = LiveState;
using I = LiveInput;

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A frame as the observations keep it: poses and timestamps, no pixels.
TrackedFrame WithoutPixels(const TrackedFrame& frame) {
  TrackedFrame kept;
  kept.image_ok = frame.image_ok;
  kept.timestamp = frame.timestamp;
  kept.unfiltered_timestamp = frame.unfiltered_timestamp;
  kept.frame_number = frame.frame_number;
  kept.transforms = frame.transforms;
  return kept;
}

struct SolveOutcome {
  std::optional<CalibrationReport> report;  // the engine's, determined or not
  std::string failure;                      // too few frames, bad data: why no report
};

SolveOutcome Solve(const TrackedSequence& poses, const LineRecords& lines, Phantom phantom,
                   const CalibrationOptions& options) {
  SolveOutcome outcome;
  try {
    CalibrationFeatures features;
    features.phantom = phantom;
    features.sequence = &poses;
    features.lines = &lines;
    features.source = options.source;
    outcome.report = Calibrate(AssembleCalibrationData(features), options);
  } catch (const UnidentifiableError& e) {
    outcome.failure = e.what();
  } catch (const InputError& e) {
    outcome.failure = e.what();
  }
  return outcome;
}

// The engine's warning about a large condition number, in `uscal calibrate`'s words; "" when
// it gave none.
std::string ConditionWarning(const CalibrationReport& report) {
  for (const std::string& warning : report.warnings) {
    if (warning.find("condition number") != std::string::npos) return warning;
  }
  return "";
}

}  // namespace

// One run's data. Owner-thread members are touched only by the owner; `detector` and `log`
// only by the one segmentation batch under way.
struct LiveCalibrationComponent::Run {
  TrackedSequence poses;          // every segmented frame, without pixels
  LineRecords lines;              // one per segmented frame
  std::vector<double> arrival_s;  // per frame added, NowSeconds() at RequestAddFrame
  std::deque<TrackedFrame> unsegmented;
  bool segmenting = false;
  bool solving = false;
  long long solve_frames = 0;    // frames in the running solve's data
  long long solved_frames = -1;  // frames in the newest finished solve's data
  long long features_at_solve = 0;
  double solve_started_time = 0;  // the newest frame's timestamp when the last solve began
  std::optional<double> first_timestamp;
  std::shared_ptr<LineDetector> detector;
  bool detector_failed = false;  // the ROI does not fit the frames: nothing is segmented
  std::shared_ptr<LinesCsvAppender> log;
  std::optional<CalibrationState> warm_start;
  SolveOutcome outcome;  // of the solve that just finished
};

LiveCalibrationComponent::LiveCalibrationComponent(JobRunner* runner, LiveCalibrationEvents events)
    : runner_(runner),
      events_(std::move(events)),
      run_(std::make_shared<Run>()),
      machine_("LiveCalibration", S::kIdle, LiveStateNames(), LiveInputNames(),
               {{S::kIdle, I::kRequestSetOptions, S::kIdle, nullptr},
                {S::kStopped, I::kRequestSetOptions, S::kStopped, nullptr},
                {S::kIdle, I::kRequestStart, S::kCollecting, [this] { NewRun(); }},
                {S::kStopped, I::kRequestStart, S::kCollecting, [this] { NewRun(); }},
                {S::kCollecting, I::kRequestAddFrame, S::kCollecting, [this] { TakeFrame(); }},
                {S::kSolving, I::kRequestAddFrame, S::kSolving, [this] { TakeFrame(); }},
                {S::kCollecting, I::kSolveDue, S::kSolving, [this] { StartSolve(); }},
                {S::kSolving, I::kSolveFinished, S::kCollecting, [this] { FinishSolve(); }},
                {S::kCollecting, I::kRequestStop, S::kStopping, [this] { FinishStopping(); }},
                {S::kSolving, I::kRequestStop, S::kStopping, nullptr},
                {S::kStopping, I::kSolveFinished, S::kStopping,
                 [this] {
                   FinishSolve();
                   FinishStopping();
                 }},
                {S::kStopping, I::kAllSolved, S::kStopped, nullptr},
                {S::kStopped, I::kRequestReset, S::kIdle, [this] { NewRun(); }}}),
      alive_(std::make_shared<LiveCalibrationComponent*>(this)) {
  options_.needs = CoverageNeedsFor(options_.phantom);
  status_.target_mm = options_.target_mm;
  status_.max_condition = options_.max_condition;
  machine_.SetTransitionObserver([this](S from, I input, S to) {
    status_.state = to;
    if (events_.state_changed) events_.state_changed(from, input, to);
  });
  machine_.SetRejectionObserver([this](S state, I input) {
    if (events_.request_rejected) {
      events_.request_rejected({state, input, LiveRejectionMessage(state, input)});
    }
  });
}

LiveCalibrationComponent::~LiveCalibrationComponent() = default;

const TrackedSequence& LiveCalibrationComponent::poses() const { return run_->poses; }
const LineRecords& LiveCalibrationComponent::lines() const { return run_->lines; }

bool LiveCalibrationComponent::RequestSetOptions(const LiveCalibrationOptions& options) {
  if (!machine_.Accepts(I::kRequestSetOptions)) return machine_.Process(I::kRequestSetOptions);
  std::string why;
  if (!options.IsValid(&why)) {
    if (events_.error) events_.error("live calibration: " + why);
    return false;
  }
  options_ = options;
  return machine_.Process(I::kRequestSetOptions);
}

bool LiveCalibrationComponent::RequestStart() {
  if (!machine_.Accepts(I::kRequestStart)) return machine_.Process(I::kRequestStart);
  if (!options_.observations_path.empty()) {
    // Opened here, on the caller's thread, so a bad path is refused before any frame.
    try {
      auto log = std::make_shared<LinesCsvAppender>(options_.observations_path);
      machine_.Process(I::kRequestStart);
      run_->log = std::move(log);
      return true;
    } catch (const InputError& e) {
      if (events_.error) events_.error(e.what());
      return false;
    }
  }
  return machine_.Process(I::kRequestStart);
}

bool LiveCalibrationComponent::RequestAddFrame(TrackedFrame frame) {
  incoming_ = std::move(frame);
  const bool accepted = machine_.Process(I::kRequestAddFrame);
  incoming_.reset();
  return accepted;
}

bool LiveCalibrationComponent::RequestStop() { return machine_.Process(I::kRequestStop); }

bool LiveCalibrationComponent::RequestReset() { return machine_.Process(I::kRequestReset); }

void LiveCalibrationComponent::NewRun() {
  // A new run: results of the old one's work still under way are dropped (they hold the
  // old Run).
  run_ = std::make_shared<Run>();
  alive_ = std::make_shared<LiveCalibrationComponent*>(this);
  status_ = LiveCalibrationStatus{};
  status_.state = machine_.state();
  status_.target_mm = options_.target_mm;
  status_.max_condition = options_.max_condition;
}

void LiveCalibrationComponent::TakeFrame() {
  Run& run = *run_;
  run.arrival_s.push_back(NowSeconds());
  run.unsegmented.push_back(std::move(*incoming_));
  ++status_.frames_received;
  status_.frames_queued = status_.frames_received - std::max(0LL, run.solved_frames);
  if (!run.segmenting) Segment();
}

void LiveCalibrationComponent::Segment() {
  std::shared_ptr<Run> run = run_;
  if (run->unsegmented.empty()) return;
  if (run->detector_failed) return run->unsegmented.clear();  // said once, when it failed
  if (!run->detector) {
    const GrayImage& image = run->unsegmented.front().image;
    LineDetectorOptions detector = options_.detector;
    if (detector.roi.boundary().empty()) {
      // The session's default: the middle 80 % (docs/line-detection.md).
      detector.roi = RoiShape::DefaultFor(image.width(), image.height()).ToRegion();
    }
    std::string why;
    if (!detector.roi.FitsInImage(image.width(), image.height())) {
      why = "the ROI " + detector.roi.description() + " extends beyond the " +
            std::to_string(image.width()) + " x " + std::to_string(image.height()) + " image";
    }
    if (!why.empty() || !detector.IsValid(&why)) {
      if (events_.error) events_.error("live calibration: line detector: " + why);
      run->detector_failed = true;
      run->unsegmented.clear();
      return;
    }
    run->detector = std::make_shared<LineDetector>(detector, image.width(), image.height());
    if (image.width() > 1) {
      const double span = (detector.roi.max_corner().x() - detector.roi.min_corner().x()) /
                          (image.width() - 1);
      options_.needs.lateral_fraction = LateralNeedWithin(span, options_.needs.lateral_fraction);
    }
  }
  run->segmenting = true;
  std::vector<TrackedFrame> batch(std::make_move_iterator(run->unsegmented.begin()),
                                  std::make_move_iterator(run->unsegmented.end()));
  run->unsegmented.clear();
  const long long first_index = static_cast<long long>(run->poses.frames.size());
  std::weak_ptr<LiveCalibrationComponent*> weak = alive_;
  JobRunner* runner = runner_;
  std::shared_ptr<LineDetector> detector = run->detector;
  std::shared_ptr<LinesCsvAppender> log = run->log;
  runner_->RunInBackground([weak, runner, run, detector, log, first_index,
                            batch = std::move(batch)]() mutable {
    auto segmented = std::make_shared<std::vector<LiveSegmentedFrame>>();
    std::string failure;
    for (size_t i = 0; i < batch.size(); ++i) {
      LiveSegmentedFrame result;
      result.index = first_index + static_cast<long long>(i);
      result.timestamp = batch[i].timestamp;
      result.detection = batch[i].image_ok ? detector->Detect(batch[i].image)
                                           : detector->Detect(GrayImage());
      if (log && failure.empty()) {
        try {
          log->Append(result.detection.ToLineRecord(static_cast<int>(result.index)));
        } catch (const InputError& e) {
          failure = e.what();
        }
      }
      segmented->push_back(std::move(result));
      batch[i] = WithoutPixels(batch[i]);
    }
    auto kept = std::make_shared<std::vector<TrackedFrame>>(std::move(batch));
    runner->PostToOwner([weak, run, segmented, kept, failure] {
      const auto self = weak.lock();
      if (!self || (*self)->run_ != run) return;
      LiveCalibrationComponent& me = **self;
      for (size_t i = 0; i < segmented->size(); ++i) {
        const LiveSegmentedFrame& frame = (*segmented)[i];
        run->poses.frames.push_back(std::move((*kept)[i]));
        run->lines.push_back(frame.detection.ToLineRecord(static_cast<int>(frame.index)));
        ++me.status_.frames_segmented;
        if (frame.detection.accepted) ++me.status_.frames_with_features;
        if (!run->first_timestamp) {
          run->first_timestamp = frame.timestamp;
          run->solve_started_time = frame.timestamp;
        }
        if (me.events_.frame_segmented) me.events_.frame_segmented(frame);
      }
      if (!failure.empty() && me.events_.error) me.events_.error(failure);
      me.FinishSegmentation(run);
    });
  });
}

void LiveCalibrationComponent::FinishSegmentation(std::shared_ptr<Run> run) {
  run->segmenting = false;
  if (!run->unsegmented.empty()) Segment();
  if (state() == S::kStopping) return FinishStopping();
  SolveIfDue();
}

void LiveCalibrationComponent::SolveIfDue() {
  const std::shared_ptr<Run>& run = run_;
  if (state() != S::kCollecting || run->solving || run->poses.frames.empty()) return;
  const double newest = run->poses.frames.back().timestamp;
  const bool enough_frames =
      status_.frames_with_features - run->features_at_solve >= options_.solve_every_frames;
  const bool enough_time = status_.frames_with_features > run->features_at_solve &&
                           newest - run->solve_started_time >= options_.solve_every_s;
  if (enough_frames || enough_time) machine_.Process(I::kSolveDue);
}

void LiveCalibrationComponent::StartSolve() {
  std::shared_ptr<Run> run = run_;
  run->solving = true;
  run->solve_frames = static_cast<long long>(run->poses.frames.size());
  run->features_at_solve = status_.frames_with_features;
  run->solve_started_time = run->poses.frames.empty() ? 0 : run->poses.frames.back().timestamp;
  CalibrationOptions options = options_.calibration;
  options.method = CalibrationMethod::kPlane;
  options.phantom_name = PhantomName(options_.phantom);
  options.report_unidentifiable = true;
  options.warm_start = run->warm_start;
  if (options.image_width == 0 && run->detector) options.image_width = run->detector->width();
  if (options.image_height == 0 && run->detector) options.image_height = run->detector->height();
  if (options.source == CalibrationOptions().source) options.source = "live frames";
  std::weak_ptr<LiveCalibrationComponent*> weak = alive_;
  JobRunner* runner = runner_;
  const Phantom phantom = options_.phantom;
  // The data of this moment: frames that arrive during the solve wait for the next one.
  auto poses = std::make_shared<TrackedSequence>(run->poses);
  auto lines = std::make_shared<LineRecords>(run->lines);
  runner_->RunInBackground([weak, runner, run, poses, lines, phantom, options] {
    auto outcome = std::make_shared<SolveOutcome>(Solve(*poses, *lines, phantom, options));
    runner->PostToOwner([weak, run, outcome] {
      const auto self = weak.lock();
      if (!self || (*self)->run_ != run) return;
      run->outcome = std::move(*outcome);
      (*self)->machine_.Process(I::kSolveFinished);
    });
  });
}

void LiveCalibrationComponent::FinishSolve() {
  Run& run = *run_;
  run.solving = false;
  run.solved_frames = run.solve_frames;
  const SolveOutcome& outcome = run.outcome;
  LiveCalibrationStatus& s = status_;
  ++s.solves_done;
  PrecisionSample sample;
  sample.frames = run.solve_frames;
  sample.frames_used = run.features_at_solve;
  sample.time_s = run.first_timestamp ? run.solve_started_time - *run.first_timestamp : 0;
  s.precision_mm.reset();
  s.good_enough = false;
  if (!outcome.report) {
    ++s.solves_failed;
    s.advice = outcome.failure;
    s.scaled_condition = 0;
  } else {
    const CalibrationReport& report = *outcome.report;
    s.coverage = CompareCoverage(report.coverage, options_.needs);
    s.scaled_condition = report.condition_numbers.scaled;
    const std::vector<std::string> engine_advice = MotionAdvice(report.coverage);
    sample.condition = s.scaled_condition;
    if (!report.unidentifiable.empty()) {
      // The words `uscal calibrate` prints for these data: its first piece of advice.
      ++s.solves_failed;
      s.advice = engine_advice.empty() ? report.unidentifiable : engine_advice.front();
    } else {
      sample.determined = true;
      sample.precision_mm = report.corner_precision_mm;
      s.precision_mm = report.corner_precision_mm;
      s.calibration = report;
      run.warm_start = CalibrationState{report.probe_from_image, report.phantom_from_reference};
      s.good_enough = report.corner_precision_mm < options_.target_mm &&
                      s.scaled_condition < options_.max_condition;
      const MotionCoverageItem* lacking = MostLacking(s.coverage);
      if (s.scaled_condition > options_.calibration.warn_scaled_condition &&
          !engine_advice.empty()) {
        s.advice = engine_advice.front();
      } else if (s.scaled_condition >= options_.max_condition &&
                 !ConditionWarning(report).empty()) {
        s.advice = ConditionWarning(report);
      } else if (s.good_enough) {
        s.advice = "good enough: the corner's predicted precision is below the target; stop";
      } else if (lacking != nullptr) {
        s.advice = MotionAdviceFor(lacking->motion, report.coverage, lacking->needed);
      } else {
        s.advice = "keep scanning with every motion: the precision improves with more frames";
      }
    }
  }
  sample.advice = s.advice;
  s.history.push_back(sample);
  if (run.solve_frames > 0) {
    s.latency_s = NowSeconds() - run.arrival_s[static_cast<size_t>(run.solve_frames - 1)];
    s.max_latency_s = std::max(s.max_latency_s, s.latency_s);
  }
  s.frames_queued = s.frames_received - run.solved_frames;
  if (events_.status_changed) events_.status_changed(s);
  // Frames that arrived during the solve may already make the next one due.
  SolveIfDue();
}

void LiveCalibrationComponent::FinishStopping() {
  Run& run = *run_;
  if (run.segmenting || run.solving) return;
  if (!run.unsegmented.empty()) return Segment();
  if (run.solved_frames == static_cast<long long>(run.poses.frames.size()) ||
      run.poses.frames.empty()) {
    machine_.Process(I::kAllSolved);
    return;
  }
  StartSolve();
}

}  // namespace uscal
