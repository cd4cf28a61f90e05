#include "core/session/live_calibration_component.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>
#include <utility>
#include <vector>

#include "core/calibration/calibration_data.h"
#include "core/calibration/n_wire_calibration.h"
#include "core/io/csv_appender.h"
#include "core/io/lines_csv.h"
#include "core/io/points_csv.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

using S = LiveState;
using I = LiveInput;

// The points CSV of the wire dots and the confirmed points: PhantomToTracker columns always
// (empty where the phantom's pose is unknown), so the header is known before the first row.
const PointsCsvLayout kObservationColumns{/*phantom=*/true, /*tip=*/false};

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
  // The coverage shown: the engine's, with the depth and lateral ranges of all the points
  // together for point observations (an N-wire frame's dots cover the phantom's span at once,
  // which the engine's per-wire ranges do not show).
  MotionCoverage coverage;
  // Wire dots with the phantom's pose known: the N-wire engine's eight unknowns are
  // determined by one frame's dots, so no rotation is needed.
  bool rotation_needed = true;
};

// The data of one solve: the frames' poses with their lines (plane phantoms), or the dots
// and confirmed points.
struct SolveData {
  LiveFeatures features = LiveFeatures::kLines;
  Phantom phantom = Phantom::kCambridge;
  TrackedSequence poses;
  LineRecords lines;
  TrackedPoints points;
  std::optional<PhantomDefinition> wires;
};

bool EveryPointHasPhantomPose(const TrackedPoints& points) {
  return std::all_of(points.begin(), points.end(),
                     [](const TrackedPoint& p) { return p.tracker_from_phantom.has_value(); });
}

CalibrationReport SolveWith(const SolveData& data, const CalibrationOptions& options) {
  if (data.features == LiveFeatures::kWireDots && !data.points.empty() &&
      EveryPointHasPhantomPose(data.points)) {
    // The phantom's pose is known (a PLUS config's Phantom->Reference, or the phantom's own
    // sensor): the N-wire engine of `uscal calibrate --plus-config`, point-to-wire.
    NWireCalibrationOptions n_wire;
    n_wire.calibration = options;
    return CalibrateNWirePhantom(data.points, *data.wires, n_wire).report;
  }
  // Otherwise the engine of `uscal calibrate --phantom P`: lines, or points (a wire phantom
  // without its pose then estimates it, Prager's 14 unknowns).
  CalibrationFeatures features;
  features.phantom = data.phantom;
  if (data.features == LiveFeatures::kLines) {
    features.sequence = &data.poses;
    features.lines = &data.lines;
  } else {
    features.points = &data.points;
  }
  features.definition = data.wires;
  features.source = options.source;
  return Calibrate(AssembleCalibrationData(features), options);
}

// The range of the points' u and v as fractions of the image (MotionCoverage's measure).
void MeasurePointSpread(const TrackedPoints& points, int width, int height,
                        MotionCoverage* coverage) {
  if (points.empty() || width < 2 || height < 2) return;
  double u_low = points[0].u, u_high = u_low, v_low = points[0].v, v_high = v_low;
  for (const TrackedPoint& p : points) {
    u_low = std::min(u_low, p.u), u_high = std::max(u_high, p.u);
    v_low = std::min(v_low, p.v), v_high = std::max(v_high, p.v);
  }
  coverage->lateral_fraction = (u_high - u_low) / (width - 1);
  coverage->depth_fraction = (v_high - v_low) / (height - 1);
}

SolveOutcome Solve(const SolveData& data, const CalibrationOptions& options) {
  SolveOutcome outcome;
  try {
    outcome.report = SolveWith(data, options);
    outcome.coverage = outcome.report->coverage;
    if (data.features != LiveFeatures::kLines) {
      MeasurePointSpread(data.points, options.image_width, options.image_height,
                         &outcome.coverage);
    }
    outcome.rotation_needed =
        !(data.features == LiveFeatures::kWireDots && EveryPointHasPhantomPose(data.points));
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

// One run's data. Owner-thread members are touched only by the owner; `segmenter` only by
// the one segmentation batch under way, `log` by it and, for the cross-wire's
// confirmations (which have no batch), by the owner.
struct LiveCalibrationComponent::Run {
  TrackedSequence poses;          // every segmented frame, without pixels
  LineRecords lines;              // plane phantoms: one per segmented frame
  TrackedPoints points;           // the wire dots, or the confirmed cross-wire points
  // Cross-wire: the newest segmented frames (pose-only) with their suggestions, newest last.
  struct Offer {
    LiveSegmentedFrame frame;
    TrackedFrame poses;
    bool confirmed = false;
  };
  std::deque<Offer> offers;
  std::vector<double> arrival_s;  // per frame added, NowSeconds() at RequestAddFrame
  std::deque<TrackedFrame> unsegmented;
  bool segmenting = false;
  bool solving = false;
  long long solve_frames = 0;    // frames in the running solve's data
  long long solved_frames = -1;  // frames in the newest finished solve's data
  long long features_at_solve = 0;
  double solve_started_time = 0;  // the newest frame's timestamp when the last solve began
  std::optional<double> first_timestamp;
  std::shared_ptr<LiveFrameSegmenter> segmenter;
  bool segmenter_failed = false;  // the options do not fit the frames: nothing is segmented
  std::shared_ptr<CsvAppender> log;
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
                {S::kCollecting, I::kRequestConfirmSuggestion, S::kCollecting, nullptr},
                {S::kSolving, I::kRequestConfirmSuggestion, S::kSolving, nullptr},
                // Frames taken before the stop are still segmented: theirs count too.
                {S::kStopping, I::kRequestConfirmSuggestion, S::kStopping, nullptr},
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
  options_.needs = LiveCoverageNeedsFor(options_.phantom);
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
const TrackedPoints& LiveCalibrationComponent::points() const { return run_->points; }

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
      const std::string header = options_.features() == LiveFeatures::kLines
                                     ? LinesCsvHeader()
                                     : PointsCsvHeader(kObservationColumns);
      auto log = std::make_shared<CsvAppender>(options_.observations_path, header);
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

bool LiveCalibrationComponent::RequestConfirmSuggestion(std::optional<long long> frame) {
  if (!machine_.Accepts(I::kRequestConfirmSuggestion)) {
    return machine_.Process(I::kRequestConfirmSuggestion);
  }
  auto refuse = [this](const std::string& why) {
    if (events_.error) events_.error("live calibration: cannot confirm: " + why);
    return false;
  };
  Run& run = *run_;
  if (options_.features() != LiveFeatures::kSuggestions) {
    return refuse(std::string("the ") + PhantomName(options_.phantom) +
                  " phantom is segmented without suggestions");
  }
  if (run.offers.empty()) return refuse("no frame has been segmented yet");
  const long long index = frame.value_or(run.offers.back().frame.index);
  auto offer = std::find_if(run.offers.begin(), run.offers.end(),
                            [index](const Run::Offer& o) { return o.frame.index == index; });
  const std::string name = "frame " + std::to_string(index);
  if (offer == run.offers.end()) {
    return refuse(name + " is not among the last " + std::to_string(kConfirmableFrames) +
                  " segmented frames");
  }
  if (offer->frame.suggestions.empty()) return refuse(name + " has no suggestion");
  if (!offer->frame.has_pose) return refuse(name + " has no valid probe pose");
  if (offer->confirmed) return refuse(name + " is confirmed already");
  const TrackedPoint point =
      ConfirmedPoint(offer->frame.suggestions.front(), offer->poses, offer->frame.index);
  if (run.log) {
    try {
      run.log->Append(PointsCsvRow(point, kObservationColumns, run.log->path(), run.points.size()));
    } catch (const InputError& e) {
      if (events_.error) events_.error(e.what());
    }
  }
  offer->confirmed = true;
  run.points.push_back(point);
  ++status_.frames_with_features;
  machine_.Process(I::kRequestConfirmSuggestion);
  if (state() == S::kStopping) {
    FinishStopping();
  } else {
    SolveIfDue();
  }
  return true;
}

void LiveCalibrationComponent::NewRun() {
  // A new run: results of the old one's work still under way are dropped (they hold the
  // old Run).
  run_ = std::make_shared<Run>();
  alive_ = std::make_shared<LiveCalibrationComponent*>(this);
  status_ = LiveCalibrationStatus{};
  status_.state = machine_.state();
  status_.features_word = LiveFeaturesWord(options_.features());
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

bool LiveCalibrationComponent::StartSegmenter(const TrackedFrame& first) {
  Run& run = *run_;
  try {
    run.segmenter =
        std::make_shared<LiveFrameSegmenter>(options_, first.image.width(), first.image.height());
  } catch (const InputError& e) {
    if (events_.error) events_.error(std::string("live calibration: ") + e.what());
    run.segmenter_failed = true;
    return false;
  }
  if (options_.features() == LiveFeatures::kLines) {
    options_.needs.lateral_fraction =
        LateralNeedWithin(run.segmenter->roi_width_fraction(), options_.needs.lateral_fraction);
  }
  return true;
}

void LiveCalibrationComponent::Segment() {
  std::shared_ptr<Run> run = run_;
  if (run->unsegmented.empty()) return;
  if (run->segmenter_failed) return run->unsegmented.clear();  // said once, when it failed
  if (!run->segmenter && !StartSegmenter(run->unsegmented.front())) {
    return run->unsegmented.clear();
  }
  run->segmenting = true;
  std::vector<TrackedFrame> batch(std::make_move_iterator(run->unsegmented.begin()),
                                  std::make_move_iterator(run->unsegmented.end()));
  run->unsegmented.clear();
  const long long first_index = static_cast<long long>(run->poses.frames.size());
  std::weak_ptr<LiveCalibrationComponent*> weak = alive_;
  JobRunner* runner = runner_;
  std::shared_ptr<LiveFrameSegmenter> segmenter = run->segmenter;
  std::shared_ptr<CsvAppender> log = run->log;
  runner_->RunInBackground([weak, runner, run, segmenter, log, first_index,
                            batch = std::move(batch)]() mutable {
    auto segmented = std::make_shared<std::vector<LiveSegmentedFrame>>();
    auto dots = std::make_shared<std::vector<TrackedPoints>>();
    std::string failure;
    for (size_t i = 0; i < batch.size(); ++i) {
      LiveSegmentedFrame result =
          segmenter->Segment(batch[i], first_index + static_cast<long long>(i));
      TrackedPoints frame_dots = segmenter->WireDots(result, batch[i]);
      if (log && failure.empty()) {
        // The rows of this frame in one write: a kill keeps a frame's dots whole or not at all.
        std::string rows;
        try {
          if (result.features == LiveFeatures::kLines) {
            rows = LinesCsvRow(result.detection.ToLineRecord(static_cast<int>(result.index)),
                               log->path());
          }
          for (const TrackedPoint& dot : frame_dots) {
            rows += PointsCsvRow(dot, kObservationColumns, log->path(), 0);
          }
          if (!rows.empty()) log->Append(rows);
        } catch (const InputError& e) {
          failure = e.what();
        }
      }
      segmented->push_back(std::move(result));
      dots->push_back(std::move(frame_dots));
      batch[i] = WithoutPixels(batch[i]);
    }
    auto kept = std::make_shared<std::vector<TrackedFrame>>(std::move(batch));
    runner->PostToOwner([weak, run, segmented, kept, dots, failure] {
      const auto self = weak.lock();
      if (!self || (*self)->run_ != run) return;
      LiveCalibrationComponent& me = **self;
      for (size_t i = 0; i < segmented->size(); ++i) {
        me.KeepSegmented(run, std::move((*segmented)[i]), std::move((*kept)[i]),
                         std::move((*dots)[i]));
      }
      if (!failure.empty() && me.events_.error) me.events_.error(failure);
      me.FinishSegmentation(run);
    });
  });
}

void LiveCalibrationComponent::KeepSegmented(const std::shared_ptr<Run>& run,
                                             LiveSegmentedFrame frame, TrackedFrame kept,
                                             TrackedPoints dots) {
  if (frame.features == LiveFeatures::kLines) {
    run->lines.push_back(frame.detection.ToLineRecord(static_cast<int>(frame.index)));
  }
  run->points.insert(run->points.end(), dots.begin(), dots.end());
  ++status_.frames_segmented;
  if (frame.has_features()) ++status_.frames_with_features;
  if (!run->first_timestamp) {
    run->first_timestamp = frame.timestamp;
    run->solve_started_time = frame.timestamp;
  }
  if (frame.features == LiveFeatures::kSuggestions) {
    run->offers.push_back({frame, kept, false});
    if (run->offers.size() > static_cast<size_t>(kConfirmableFrames)) run->offers.pop_front();
  }
  run->poses.frames.push_back(std::move(kept));
  // The observer may confirm this frame's suggestion at once (--confirm-all).
  if (events_.frame_segmented) events_.frame_segmented(frame);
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
  options.method = MethodOf(options_.phantom);
  options.phantom_name = PhantomName(options_.phantom);
  options.report_unidentifiable = true;
  options.warm_start = run->warm_start;
  if (options.image_width == 0 && run->segmenter) options.image_width = run->segmenter->width();
  if (options.image_height == 0 && run->segmenter) {
    options.image_height = run->segmenter->height();
  }
  if (options.source == CalibrationOptions().source) options.source = "live frames";
  std::weak_ptr<LiveCalibrationComponent*> weak = alive_;
  JobRunner* runner = runner_;
  // The data of this moment: frames that arrive during the solve wait for the next one.
  auto data = std::make_shared<SolveData>();
  data->features = options_.features();
  data->phantom = options_.phantom;
  if (data->features == LiveFeatures::kLines) {
    data->poses = run->poses;
    data->lines = run->lines;
  } else {
    data->points = run->points;
  }
  if (options_.wire_setup) data->wires = options_.wire_setup->phantom;
  runner_->RunInBackground([weak, runner, run, data, options] {
    auto outcome = std::make_shared<SolveOutcome>(Solve(*data, options));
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
    CoverageNeeds needs = options_.needs;
    if (!outcome.rotation_needed) {
      needs.tilt_deg = needs.rock_deg = needs.twist_deg = 0;
      needs.two_axes_rule = false;
    }
    s.coverage = CompareCoverage(outcome.coverage, needs);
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
      s.engine = report.method;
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
        s.advice = MotionAdviceFor(lacking->motion, outcome.coverage, lacking->needed);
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
  const bool all_used = run.solved_frames == static_cast<long long>(run.poses.frames.size()) &&
                        run.features_at_solve == status_.frames_with_features;
  if (all_used || run.poses.frames.empty()) {
    machine_.Process(I::kAllSolved);
    return;
  }
  StartSolve();
}

}  // namespace uscal
