// The live calibration component (issue 20): its table tells the whole truth (every request
// in every state is accepted exactly when the table accepts it, and a refusal is reported
// with the state, the request and advice in words), frames are kept while a solve runs, the
// observations file holds every segmented frame, and the status follows the solves.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/io/lines_csv.h"
#include "core/session/live_calibration_component.h"
#include "core/simulation/simulator.h"
#include "tests/core/session/small_scan.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::SteppedJobRunner;
using S = LiveState;
using I = LiveInput;

const TrackedSequence& SmallScanOf(Phantom phantom) {
  static const TrackedSequence cambridge = [] {
    SimulationOptions options = testing::SmallScan(Phantom::kCambridge, 3);
    options.frames = 40;
    return Simulate(options).sequence;
  }();
  static const TrackedSequence cross_wire = [] {
    SimulationOptions options = testing::SmallScan(Phantom::kCrossWire, 3);
    options.frames = 40;
    return Simulate(options).sequence;
  }();
  return phantom == Phantom::kCrossWire ? cross_wire : cambridge;
}

const TrackedSequence& SmallCambridgeScan() { return SmallScanOf(Phantom::kCambridge); }

LiveCalibrationOptions SmallOptions(const std::string& observations = "",
                                    Phantom phantom = Phantom::kCambridge) {
  LiveCalibrationOptions options = LiveCalibrationOptions::For(phantom);
  options.solve_every_frames = 1;
  options.observations_path = observations;
  return options;
}

// A component driven to `state` through its requests; the runner holds the work under way.
// For the cross-wire, Collecting and later states hold two segmented frames with a suggestion
// that are not confirmed; Solving was reached by confirming the older one.
struct Driven {
  Phantom phantom;
  SteppedJobRunner runner;
  std::vector<LiveRejection> rejections;
  std::vector<std::string> errors;
  std::vector<long long> suggested;  // frames segmented with a suggestion
  std::unique_ptr<LiveCalibrationComponent> live;
  size_t next_frame = 0;

  explicit Driven(S state, Phantom phantom_ = Phantom::kCambridge) : phantom(phantom_) {
    LiveCalibrationEvents events;
    events.request_rejected = [this](const LiveRejection& r) { rejections.push_back(r); };
    events.error = [this](const std::string& message) { errors.push_back(message); };
    events.frame_segmented = [this](const LiveSegmentedFrame& frame) {
      if (!frame.suggestions.empty()) suggested.push_back(frame.index);
    };
    live = std::make_unique<LiveCalibrationComponent>(&runner, events);
    EXPECT_TRUE(live->RequestSetOptions(SmallOptions("", phantom)));
    if (state == S::kIdle) return;
    EXPECT_TRUE(live->RequestStart());
    if (phantom == Phantom::kCrossWire) {
      while (suggested.size() < 2 && next_frame < 40) {
        EXPECT_TRUE(AddFrame());
        runner.Finish();
      }
      EXPECT_EQ(suggested.size(), 2u);
    }
    if (state == S::kCollecting) return;
    if (phantom == Phantom::kCrossWire) {
      // The confirmation makes a solve due; the runner holds it.
      EXPECT_TRUE(live->RequestConfirmSuggestion(suggested.front()));
    }
    // A solve is due after the first frame with a line: segmented, then the solve waits.
    while (live->state() == S::kCollecting) {
      EXPECT_TRUE(AddFrame());
      runner.Finish();
    }
    EXPECT_EQ(live->state(), S::kSolving);
    if (state == S::kSolving) return;
    EXPECT_TRUE(live->RequestStop());
    EXPECT_EQ(live->state(), S::kStopping);
    if (state == S::kStopping) return;
    while (!runner.idle()) runner.Finish();
    EXPECT_EQ(live->state(), S::kStopped);
  }

  bool AddFrame() {
    const TrackedSequence& scan = SmallScanOf(phantom);
    return live->RequestAddFrame(scan.frames[next_frame++ % scan.frames.size()]);
  }
};

// Every request a caller can send, with valid arguments.
const std::map<I, std::function<bool(Driven&)>>& Requests() {
  static const std::map<I, std::function<bool(Driven&)>> requests = {
      {I::kRequestSetOptions,
       [](Driven& d) { return d.live->RequestSetOptions(SmallOptions("", d.phantom)); }},
      {I::kRequestStart, [](Driven& d) { return d.live->RequestStart(); }},
      {I::kRequestAddFrame, [](Driven& d) { return d.AddFrame(); }},
      {I::kRequestStop, [](Driven& d) { return d.live->RequestStop(); }},
      {I::kRequestReset, [](Driven& d) { return d.live->RequestReset(); }},
      {I::kRequestConfirmSuggestion,
       [](Driven& d) { return d.live->RequestConfirmSuggestion(d.suggested.back()); }},
  };
  return requests;
}

class EveryRequestTest : public ::testing::TestWithParam<Phantom> {};

TEST_P(EveryRequestTest, EveryRequestInEveryStateIsAcceptedExactlyWhenTheTableSays) {
  const Phantom phantom = GetParam();
  int refused = 0;
  for (const auto& [state, state_name] : LiveStateNames()) {
    for (const auto& [input, input_name] : LiveInputNames()) {
      if (!IsLiveRequest(input)) continue;
      SCOPED_TRACE(state_name + " / " + input_name);
      ASSERT_EQ(Requests().count(input), 1u) << "a request without a test: " << input_name;
      Driven driven(state, phantom);
      ASSERT_EQ(driven.live->state(), state);
      const bool table_accepts = driven.live->machine().Accepts(input);
      driven.rejections.clear();
      if (input == I::kRequestConfirmSuggestion && driven.suggested.empty()) {
        driven.suggested.push_back(0);  // a plane phantom's frame: it has no suggestion
      }
      const bool accepted = Requests().at(input)(driven);
      const bool plane_confirm = input == I::kRequestConfirmSuggestion &&
                                 phantom != Phantom::kCrossWire && table_accepts;
      if (plane_confirm) {
        // Accepted by the table, refused by the component: a plane phantom has no
        // suggestions. One error, no state change.
        EXPECT_FALSE(accepted);
        ASSERT_EQ(driven.errors.size(), 1u);
        EXPECT_NE(driven.errors[0].find("without suggestions"), std::string::npos);
        EXPECT_EQ(driven.live->state(), state);
        continue;
      }
      EXPECT_EQ(accepted, table_accepts);
      EXPECT_TRUE(driven.errors.empty()) << driven.errors.front();
      if (table_accepts) {
        EXPECT_TRUE(driven.rejections.empty());
        continue;
      }
      ++refused;
      EXPECT_EQ(driven.live->state(), state) << "a refused request changed the state";
      ASSERT_EQ(driven.rejections.size(), 1u) << "a refusal must be reported once";
      EXPECT_EQ(driven.rejections[0].state, state);
      EXPECT_EQ(driven.rejections[0].input, input);
      EXPECT_NE(driven.rejections[0].message.find("is not possible now"), std::string::npos)
          << driven.rejections[0].message;
    }
  }
  // Idle refuses add, stop, reset, confirm; Collecting and Solving refuse options, start,
  // reset; Stopping refuses all but confirm (frames taken before the stop are still
  // segmented); Stopped refuses add, stop and confirm.
  EXPECT_EQ(refused, 4 + 3 + 3 + 5 + 3);
}

INSTANTIATE_TEST_SUITE_P(Phantoms, EveryRequestTest,
                         ::testing::Values(Phantom::kCambridge, Phantom::kCrossWire),
                         [](const ::testing::TestParamInfo<Phantom>& param_info) {
                           return param_info.param == Phantom::kCrossWire ? std::string("CrossWire")
                                                                    : std::string("Cambridge");
                         });

TEST(LiveCalibrationComponentTest, OutcomesAreNotRequests) {
  for (const I input : {I::kSolveDue, I::kSolveFinished, I::kAllSolved}) {
    EXPECT_FALSE(IsLiveRequest(input)) << LiveInputName(input);
  }
}

TEST(LiveCalibrationComponentTest, InvalidOptionsAreRefusedWithTheReason) {
  Driven driven(S::kIdle);
  LiveCalibrationOptions options = SmallOptions();
  options.target_mm = 0;
  EXPECT_FALSE(driven.live->RequestSetOptions(options));
  ASSERT_EQ(driven.errors.size(), 1u);
  EXPECT_NE(driven.errors[0].find("target"), std::string::npos) << driven.errors[0];
  options = SmallOptions();
  options.phantom = Phantom::kPointer;
  EXPECT_FALSE(driven.live->RequestSetOptions(options));
  EXPECT_NE(driven.errors.back().find("plane phantoms"), std::string::npos) << driven.errors.back();
  // A wire phantom without N patterns cannot be segmented live.
  options.phantom = Phantom::kThreeWire;
  EXPECT_FALSE(driven.live->RequestSetOptions(options));
  EXPECT_NE(driven.errors.back().find("N patterns"), std::string::npos) << driven.errors.back();
  EXPECT_EQ(driven.live->options().phantom, Phantom::kCambridge);  // unchanged
}

TEST(LiveCalibrationComponentTest, FramesThatArriveDuringASolveWaitForTheNextOne) {
  Driven driven(S::kSolving);
  const long long before = driven.live->status().frames_received;
  // The solve is held by the runner: five frames arrive meanwhile.
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(driven.AddFrame());
  EXPECT_EQ(driven.live->status().frames_received, before + 5);
  EXPECT_EQ(driven.live->state(), S::kSolving);
  while (!driven.runner.idle()) driven.runner.Finish();
  // None is dropped: all are segmented and a later solve used them.
  EXPECT_EQ(driven.live->status().frames_segmented, before + 5);
  EXPECT_GE(driven.live->status().solves_done, 2);
  EXPECT_EQ(driven.live->status().history.back().frames, before + 5);
  EXPECT_EQ(driven.live->status().frames_queued, 0);
}

TEST(LiveCalibrationComponentTest, ObservationsFileHoldsEverySegmentedFrameAsItArrives) {
  const std::string dir = testing::TempDir("live_observations");
  const std::string path = dir + "/live.lines.csv";
  InlineJobRunner runner;
  LiveCalibrationComponent live(&runner);
  LiveCalibrationOptions options = SmallOptions(path);
  options.solve_every_frames = 10;
  ASSERT_TRUE(live.RequestSetOptions(options));
  ASSERT_TRUE(live.RequestStart());
  const TrackedSequence& scan = SmallCambridgeScan();
  for (int i = 0; i < 25; ++i) {
    ASSERT_TRUE(live.RequestAddFrame(scan.frames[i]));
    // Readable after every frame, while the component still runs.
    const LineRecords kept = ReadLinesCsv(path);
    ASSERT_EQ(kept.size(), static_cast<size_t>(i + 1));
    EXPECT_EQ(kept.back().frame, i);
    EXPECT_EQ(kept.back().accepted, live.lines().back().accepted);
  }
  ASSERT_TRUE(live.RequestStop());
  EXPECT_EQ(live.state(), S::kStopped);
  EXPECT_EQ(live.poses().frames.size(), 25u);
  EXPECT_TRUE(live.poses().frames[0].image.empty()) << "the pixels are not kept";
}

TEST(LiveCalibrationComponentTest, AnObservationsFileThatCannotBeCreatedRefusesTheStart) {
  Driven driven(S::kIdle);
  ASSERT_TRUE(driven.live->RequestSetOptions(SmallOptions("/nonexistent-folder/live.lines.csv")));
  EXPECT_FALSE(driven.live->RequestStart());
  EXPECT_EQ(driven.live->state(), S::kIdle);
  ASSERT_EQ(driven.errors.size(), 1u);
  EXPECT_NE(driven.errors[0].find("/nonexistent-folder/live.lines.csv"), std::string::npos);
}

TEST(LiveCalibrationComponentTest, StatusFollowsTheSolvesAndStopKeepsTheLastCalibration) {
  InlineJobRunner runner;
  std::vector<LiveCalibrationStatus> statuses;
  LiveCalibrationEvents events;
  events.status_changed = [&](const LiveCalibrationStatus& s) { statuses.push_back(s); };
  LiveCalibrationComponent live(&runner, events);
  LiveCalibrationOptions options = SmallOptions();
  options.solve_every_frames = 10;
  ASSERT_TRUE(live.RequestSetOptions(options));
  ASSERT_TRUE(live.RequestStart());
  for (const TrackedFrame& frame : SmallCambridgeScan().frames) live.RequestAddFrame(frame);
  ASSERT_TRUE(live.RequestStop());
  ASSERT_FALSE(statuses.empty());
  const LiveCalibrationStatus& last = live.status();
  EXPECT_EQ(last.state, S::kStopped);
  EXPECT_EQ(last.solves_done, static_cast<int>(statuses.size()));
  EXPECT_EQ(last.history.size(), statuses.size());
  EXPECT_EQ(last.history.back().frames, 40);
  EXPECT_EQ(last.coverage.size(), 5u);
  EXPECT_FALSE(last.advice.empty());
  ASSERT_TRUE(last.calibration.has_value()) << last.advice;
  EXPECT_TRUE(last.precision_mm.has_value());
  EXPECT_EQ(last.good_enough,
            *last.precision_mm < options.target_mm && last.scaled_condition < 100);
  EXPECT_NE(last.BriefReport().find("solve " + std::to_string(last.solves_done)),
            std::string::npos);
  EXPECT_NE(last.ToJson().find("\"live\""), std::string::npos);
}

TEST(LiveCalibrationComponentTest, TheLateralNeedFollowsTheRoi) {
  // A line cannot reach past the ROI: a ROI over 40 % of the width needs 35 %, not 75 %.
  InlineJobRunner runner;
  LiveCalibrationComponent live(&runner, {});
  LiveCalibrationOptions options = SmallOptions();
  options.solve_every_frames = 10;
  const GrayImage& image = SmallCambridgeScan().frames.front().image;
  const int roi_width = (image.width() - 1) * 2 / 5;
  options.detector.roi = RegionOfInterest::Rectangle(image.width() / 4, image.height() / 10,
                                                     roi_width, image.height() * 8 / 10);
  ASSERT_TRUE(live.RequestSetOptions(options));
  ASSERT_TRUE(live.RequestStart());
  for (const TrackedFrame& frame : SmallCambridgeScan().frames) live.RequestAddFrame(frame);
  ASSERT_TRUE(live.RequestStop());
  const LiveCalibrationStatus& last = live.status();
  ASSERT_EQ(last.coverage.size(), 5u);
  const MotionCoverageItem& lateral = last.coverage.back();
  EXPECT_EQ(lateral.motion, LiveMotion::kLateral);
  const double span = static_cast<double>(roi_width) / (image.width() - 1);
  EXPECT_NEAR(lateral.needed, 100 * (span - 0.05), 1e-9);
  EXPECT_LE(lateral.measured, 100 * span + 1e-9);
  EXPECT_TRUE(lateral.met()) << lateral.measured << " of " << lateral.needed;
}

}  // namespace
}  // namespace uscal
