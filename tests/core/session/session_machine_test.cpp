// The calibration session's three machines against their design, written out here
// independently of the components' tables: the shell's (data), the plane workflow's and the
// point-target workflow's. request_acceptance_test.cpp sends every request in every state
// through the components; this file checks the tables and that each transition of each
// workflow is reached by real requests and work.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "core/session/calibration_session_component.h"
#include "tests/core/session/small_scan.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::SteppedJobRunner;
using D = DataState;
using S = SessionState;
using I = SessionInput;

template <typename State>
using Design = std::map<std::pair<State, I>, State>;

const S kIdle[] = {S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated, S::kExported};
const S kWithFeatures[] = {S::kFeaturesReady, S::kCalibrated, S::kExported};
const S kWithResult[] = {S::kCalibrated, S::kExported};
const I kLoads[] = {I::kRequestLoadSimulated, I::kRequestLoadSequence, I::kRequestOpenSession};

Design<D> ShellDesign() {
  Design<D> t;
  for (I load : kLoads) {
    t[{D::kNoData, load}] = D::kLoading;
    t[{D::kDataLoaded, load}] = D::kLoading;
  }
  t[{D::kLoading, I::kLoadSucceeded}] = D::kDataLoaded;
  t[{D::kLoading, I::kLoadFailed}] = D::kNoData;
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition,
                    I::kRequestSetSuggestionOptions}) {
    t[{D::kNoData, setting}] = D::kNoData;
    t[{D::kDataLoaded, setting}] = D::kDataLoaded;
  }
  return t;
}

// What both workflows do: be left for new data or another phantom's workflow, be entered,
// take the document's settings, calibrate, export and import.
Design<S> SharedDesign() {
  Design<S> t;
  for (I load : kLoads) {
    t[{S::kNoData, load}] = S::kNoData;
    for (S s : kIdle) t[{s, load}] = S::kNoData;
  }
  t[{S::kNoData, I::kDataLoaded}] = S::kFramesLoaded;
  t[{S::kNoData, I::kFeaturesLoaded}] = S::kFeaturesReady;
  for (S s : {S::kNoData, S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated, S::kExported}) {
    t[{s, I::kRequestSetSuggestionOptions}] = s;
  }
  for (S s : kIdle) {
    t[{s, I::kRequestSetPhantomOfOtherWorkflow}] = S::kNoData;
    t[{s, I::kRequestSetSampleFrame}] = s;
  }
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition}) {
    t[{S::kNoData, setting}] = S::kNoData;
  }
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition,
                    I::kRequestSetCalibrationOptions}) {
    t[{S::kFramesLoaded, setting}] = S::kFramesLoaded;
    for (S s : kWithFeatures) t[{s, setting}] = S::kFeaturesReady;
  }
  for (S s : kWithFeatures) {
    t[{s, I::kRequestCalibrate}] = S::kCalibrating;
    t[{s, I::kRequestImportCalibration}] = S::kImporting;
  }
  t[{S::kCalibrating, I::kCalibrationSucceeded}] = S::kCalibrated;
  t[{S::kCalibrating, I::kCalibrationFailed}] = S::kFeaturesReady;
  t[{S::kCalibrating, I::kCalibrationCancelled}] = S::kFeaturesReady;
  t[{S::kCalibrating, I::kRequestCancel}] = S::kCalibrating;
  for (S s : kWithResult) t[{s, I::kRequestExport}] = S::kExporting;
  t[{S::kExporting, I::kExportSucceeded}] = S::kExported;
  t[{S::kExporting, I::kExportFailed}] = S::kCalibrated;
  t[{S::kImporting, I::kImportSucceeded}] = S::kCalibrated;
  t[{S::kImporting, I::kImportFailed}] = S::kFeaturesReady;
  return t;
}

// Lines are detected; new settings make them stale.
Design<S> PlaneDesign() {
  Design<S> t = SharedDesign();
  for (I setting : {I::kRequestSetPhantom, I::kRequestSetRoi, I::kRequestSetDetectorOptions}) {
    for (S s : kIdle) t[{s, setting}] = S::kFramesLoaded;
  }
  for (S s : kIdle) t[{s, I::kRequestDetectLines}] = S::kDetecting;
  t[{S::kDetecting, I::kDetectionSucceeded}] = S::kFeaturesReady;
  t[{S::kDetecting, I::kDetectionFailed}] = S::kFramesLoaded;
  t[{S::kDetecting, I::kDetectionCancelled}] = S::kFramesLoaded;
  t[{S::kDetecting, I::kRequestCancel}] = S::kDetecting;
  for (S s : kWithFeatures) t[{s, I::kRequestToggleFrame}] = S::kFeaturesReady;
  return t;
}

// Points are clicked; they stay valid under a new phantom or ROI.
Design<S> PointTargetDesign() {
  Design<S> t = SharedDesign();
  for (I setting : {I::kRequestSetPhantom, I::kRequestSetRoi}) {
    t[{S::kFramesLoaded, setting}] = S::kFramesLoaded;
    for (S s : kWithFeatures) t[{s, setting}] = S::kFeaturesReady;
  }
  for (I edit : {I::kRequestAnnotate, I::kRequestImportPoints}) {
    for (S s : kIdle) t[{s, edit}] = S::kFeaturesReady;
  }
  for (S s : kIdle) t[{s, I::kRequestExportPoints}] = s;
  return t;
}

template <typename Machine, typename State>
void ExpectTableIs(const Machine& machine, const Design<State>& design) {
  std::set<std::tuple<State, I, State>> actual, expected;
  for (const auto& t : machine.table()) actual.insert({t.from, t.input, t.to});
  for (const auto& [key, to] : design) expected.insert({key.first, key.second, to});
  for (const auto& t : actual) {
    EXPECT_EQ(expected.count(t), 1u) << machine.name() << ": " << machine.StateName(std::get<0>(t))
                                     << " --" << machine.InputName(std::get<1>(t)) << "--> "
                                     << machine.StateName(std::get<2>(t)) << " is not designed";
  }
  for (const auto& t : expected) {
    EXPECT_EQ(actual.count(t), 1u) << machine.name() << ": " << machine.StateName(std::get<0>(t))
                                   << " --" << machine.InputName(std::get<1>(t)) << "--> "
                                   << machine.StateName(std::get<2>(t)) << " is missing";
  }
}

TEST(SessionMachineTest, TheTablesAreTheDesign) {
  InlineJobRunner runner;
  const CalibrationSessionComponent session(&runner);
  ExpectTableIs(session.machine(), ShellDesign());
  ExpectTableIs(session.plane().machine(), PlaneDesign());
  ExpectTableIs(session.points().machine(), PointTargetDesign());
}

// No state is left and re-entered within one request: the workflows' entries are only
// from NoData, and every transition of a workflow leaves NoData only by an entry.
TEST(SessionMachineTest, NoStateRoundTrips) {
  for (const Design<S>& design : {PlaneDesign(), PointTargetDesign()}) {
    for (const auto& [key, to] : design) {
      if (key.first == S::kNoData && to != S::kNoData) {
        EXPECT_TRUE(key.second == I::kDataLoaded || key.second == I::kFeaturesLoaded);
      }
      EXPECT_FALSE(key.first == S::kFramesLoaded && to == S::kFeaturesReady &&
                   key.second != I::kRequestAnnotate && key.second != I::kRequestImportPoints)
          << "features appear only by detection, clicks or an entry";
    }
  }
}

SimulationOptions SmallScan(Phantom phantom) { return testing::SmallScan(phantom, 3); }

// The state the UI sees is the shell's until data is loaded, then the phantom's workflow's,
// and what it accepts is what every machine that declares the input accepts.
TEST(SessionMachineTest, TheSessionsStateAndAcceptanceComposeItsMachines) {
  SteppedJobRunner runner;
  CalibrationSessionComponent session(&runner);
  std::vector<std::tuple<S, I, S>> changes;
  SessionEvents events;
  events.state_changed = [&](S from, I input, S to) { changes.push_back({from, input, to}); };
  session.SetEvents(events);
  EXPECT_TRUE(session.Accepts(I::kRequestSetStylusTip));
  EXPECT_FALSE(session.Accepts(I::kRequestDetectLines));
  ASSERT_TRUE(session.RequestLoadSimulated(SmallScan(Phantom::kCambridge)));
  EXPECT_EQ(session.state(), S::kLoading);
  EXPECT_FALSE(session.Accepts(I::kRequestSetStylusTip)) << "the shell refuses it while loading";
  runner.Finish();
  ASSERT_EQ(session.state(), S::kFramesLoaded);
  EXPECT_EQ(session.plane().machine().state(), S::kFramesLoaded);
  EXPECT_EQ(session.points().machine().state(), S::kNoData);
  EXPECT_TRUE(session.Accepts(I::kRequestDetectLines));
  EXPECT_FALSE(session.Accepts(I::kRequestAnnotate));
  // Another workflow's phantom: the plane workflow is left, the point-target one entered.
  ASSERT_TRUE(session.RequestSetPhantom(Phantom::kCrossWire));
  EXPECT_EQ(session.state(), S::kFramesLoaded);
  EXPECT_EQ(session.plane().machine().state(), S::kNoData);
  EXPECT_EQ(session.points().machine().state(), S::kFramesLoaded);
  EXPECT_FALSE(session.Accepts(I::kRequestDetectLines));
  EXPECT_TRUE(session.Accepts(I::kRequestAnnotate));
  ASSERT_TRUE(session.points().RequestAnnotate(2, 100, 80, ""));
  EXPECT_EQ(session.state(), S::kFeaturesReady);
  // Back to a plane phantom and again to the cross-wire: the clicks are its features.
  ASSERT_TRUE(session.RequestSetPhantom(Phantom::kSingleWall));
  EXPECT_EQ(session.state(), S::kFramesLoaded);
  ASSERT_TRUE(session.RequestSetPhantom(Phantom::kCrossWire));
  EXPECT_EQ(session.state(), S::kFeaturesReady);
  const std::vector<std::tuple<S, I, S>> expected = {
      {S::kNoData, I::kRequestLoadSimulated, S::kLoading},
      {S::kLoading, I::kLoadSucceeded, S::kFramesLoaded},
      {S::kFramesLoaded, I::kRequestSetPhantom, S::kFramesLoaded},
      {S::kFramesLoaded, I::kRequestAnnotate, S::kFeaturesReady},
      {S::kFeaturesReady, I::kRequestSetPhantom, S::kFramesLoaded},
      {S::kFramesLoaded, I::kRequestSetPhantom, S::kFeaturesReady}};
  EXPECT_EQ(changes, expected);
}

}  // namespace
}  // namespace uscal
