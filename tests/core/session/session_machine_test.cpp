// Every transition and every invalid input of the calibration session's machine, driven
// through the component's public requests and real work (simulated scans, the line
// detector, the calibration engine, real files), not by pushing inputs into the table.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "core/io/phantom_json.h"
#include "core/io/sequence_metafile.h"
#include "core/session/calibration_session_component.h"
#include "core/util/atomic_file.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::SteppedJobRunner;
using S = SessionState;
using I = SessionInput;

// The design, written out independently of the component's table: (from, input) -> to.
const std::map<std::pair<S, I>, S>& ExpectedTable() {
  static const std::map<std::pair<S, I>, S> table = [] {
    std::map<std::pair<S, I>, S> t;
    const S idle[] = {S::kNoData, S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated, S::kExported};
    for (S s : idle) {
      t[{s, I::kRequestLoadSimulated}] = S::kLoading;
      t[{s, I::kRequestLoadSequence}] = S::kLoading;
      t[{s, I::kRequestOpenSession}] = S::kLoading;
    }
    t[{S::kLoading, I::kLoadSucceeded}] = S::kFramesLoaded;
    t[{S::kLoading, I::kLoadFailed}] = S::kNoData;
    const S data[] = {S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated, S::kExported};
    for (S s : data) {
      for (I setting : {I::kRequestSetPhantom, I::kRequestSetRoi, I::kRequestSetDetectorOptions}) {
        t[{s, setting}] = S::kFramesLoaded;
      }
      t[{s, I::kRequestSetSampleFrame}] = s;
      t[{s, I::kRequestDetectLines}] = S::kDetecting;
    }
    t[{S::kDetecting, I::kDetectionSucceeded}] = S::kFeaturesReady;
    t[{S::kDetecting, I::kDetectionFailed}] = S::kFramesLoaded;
    t[{S::kDetecting, I::kDetectionCancelled}] = S::kFramesLoaded;
    t[{S::kDetecting, I::kRequestCancel}] = S::kDetecting;
    t[{S::kFramesLoaded, I::kFeaturesRestored}] = S::kFeaturesReady;
    t[{S::kFramesLoaded, I::kRequestSetCalibrationOptions}] = S::kFramesLoaded;
    for (S s : {S::kFeaturesReady, S::kCalibrated, S::kExported}) {
      t[{s, I::kRequestToggleFrame}] = S::kFeaturesReady;
      t[{s, I::kRequestSetCalibrationOptions}] = S::kFeaturesReady;
      t[{s, I::kRequestCalibrate}] = S::kCalibrating;
      t[{s, I::kRequestImportCalibration}] = S::kImporting;
    }
    t[{S::kCalibrating, I::kCalibrationSucceeded}] = S::kCalibrated;
    t[{S::kCalibrating, I::kCalibrationFailed}] = S::kFeaturesReady;
    t[{S::kCalibrating, I::kCalibrationCancelled}] = S::kFeaturesReady;
    t[{S::kCalibrating, I::kRequestCancel}] = S::kCalibrating;
    for (S s : {S::kCalibrated, S::kExported}) t[{s, I::kRequestExport}] = S::kExporting;
    t[{S::kExporting, I::kExportSucceeded}] = S::kExported;
    t[{S::kExporting, I::kExportFailed}] = S::kCalibrated;
    t[{S::kImporting, I::kImportSucceeded}] = S::kCalibrated;
    t[{S::kImporting, I::kImportFailed}] = S::kFeaturesReady;
    // Point targets: clicks are features; exporting them changes nothing.
    for (I edit : {I::kRequestAnnotate, I::kRequestImportPoints}) {
      for (S s : data) t[{s, edit}] = S::kFeaturesReady;
    }
    for (S s : data) t[{s, I::kRequestExportPoints}] = s;
    for (S s : {S::kNoData, S::kFramesLoaded, S::kFeaturesReady, S::kCalibrated, S::kExported}) {
      t[{s, I::kRequestSetSuggestionOptions}] = s;
    }
    for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition}) {
      for (S s : {S::kNoData, S::kFramesLoaded, S::kFeaturesReady}) t[{s, setting}] = s;
      for (S s : {S::kCalibrated, S::kExported}) t[{s, setting}] = S::kFeaturesReady;
    }
    return t;
  }();
  return table;
}

const std::vector<S> kAllStates = {S::kNoData,      S::kLoading,    S::kFramesLoaded,
                                   S::kDetecting,   S::kFeaturesReady, S::kCalibrating,
                                   S::kCalibrated,  S::kExporting,  S::kExported,
                                   S::kImporting};

std::vector<I> AllInputs() {
  std::vector<I> inputs;
  for (int i = 0; i <= static_cast<int>(I::kRequestSetSuggestionOptions); ++i) {
    inputs.push_back(static_cast<I>(i));
  }
  return inputs;
}

// A scan small enough to run every transition in a few seconds, with enough motion for a
// well-posed plane calibration.
SimulationOptions SmallScan(ScanProtocol protocol = ScanProtocol::kPaper) {
  SimulationOptions options;
  options.phantom = SimulatedPhantom::kCambridge;
  options.frames = 30;
  options.seed = 3;
  options.protocol = protocol;
  options.width = 320;
  options.height = 240;
  return options;
}

// Files every test may use: a sequence, a saved session with lines, a calibration XML and
// a broken one.
struct Files {
  std::string dir, sequence, session_with_lines, calibration, broken, points, phantom_definition;
};

const Files& SharedFiles() {
  static const Files files = [] {
    Files f;
    f.dir = testing::TempDir("session_machine");
    f.sequence = f.dir + "/scan.igs.mha";
    f.session_with_lines = f.dir + "/lines_session.json";
    f.calibration = f.dir + "/calibration.xml";
    f.broken = f.dir + "/broken.xml";
    f.points = f.dir + "/points.csv";
    f.phantom_definition = f.dir + "/three_wire.json";
    WritePhantomDefinition(BuiltInThreeWirePhantom(), f.phantom_definition);
    InlineJobRunner runner;
    CalibrationSessionComponent session(&runner);
    session.RequestLoadSimulated(SmallScan());
    // A point of this scan's frame 2 with its pose, as a points CSV of this data.
    session.RequestAnnotate(2, 100.25, 80.5, "");
    session.RequestExportPoints(f.points);
    session.RequestClearFrame(2);
    WriteSequenceMetafile(*session.sequence(), f.sequence);
    session.RequestDetectLines();
    session.SetAutosavePath(f.session_with_lines);  // saved now: FeaturesReady, no result
    session.SetAutosavePath("");
    session.RequestCalibrate();
    session.RequestExport(f.calibration, CalibrationFileFormat::kIgstkXml);
    WriteFileAtomically(f.broken, "<precomputed_transform><description>x</description>");
    return f;
  }();
  return files;
}

// A session under test with the means to drive it, and what it reported.
class SessionDriver {
 public:
  SessionDriver() : session_(&runner_) {
    SessionEvents events;
    events.request_rejected = [this](const SessionRejection& r) { rejections_.push_back(r); };
    events.state_changed = [this](S, I, S to) {
      // Exporting and Importing last only inside their request: look at them as they pass.
      if (to == S::kExporting || to == S::kImporting) {
        std::set<I> accepted;
        for (I input : AllInputs()) {
          if (session_.Accepts(input)) accepted.insert(input);
        }
        transient_accepts_[to] = accepted;
      }
    };
    session_.SetEvents(events);
  }

  void Finish() { runner_.Finish(); }

  // Gets into `state` through requests and real work.
  void DriveTo(S state) {
    const Files& f = SharedFiles();
    switch (state) {
      case S::kNoData: return;
      case S::kLoading: session_.RequestLoadSimulated(SmallScan()); return;
      case S::kFramesLoaded: DriveTo(S::kLoading); Finish(); return;
      case S::kDetecting: DriveTo(S::kFramesLoaded); session_.RequestDetectLines(); return;
      case S::kFeaturesReady: DriveTo(S::kDetecting); Finish(); return;
      case S::kCalibrating: DriveTo(S::kFeaturesReady); session_.RequestCalibrate(); return;
      case S::kCalibrated: DriveTo(S::kCalibrating); Finish(); return;
      case S::kExporting:
      case S::kExported:
        DriveTo(S::kCalibrated);
        session_.RequestExport(f.dir + "/exported.xml", CalibrationFileFormat::kIgstkXml);
        return;
      case S::kImporting:
        DriveTo(S::kFeaturesReady);
        session_.RequestImportCalibration(f.calibration);
        return;
    }
  }

  // Sends request `input` with a valid argument; returns what the request returned.
  bool Request(I input) {
    const Files& f = SharedFiles();
    switch (input) {
      case I::kRequestLoadSimulated: return session_.RequestLoadSimulated(SmallScan());
      case I::kRequestLoadSequence:
        return session_.RequestLoadSequence(f.sequence, SimulatedPhantom::kCambridge);
      case I::kRequestOpenSession: return session_.RequestOpenSession(f.session_with_lines);
      case I::kRequestSetPhantom: return session_.RequestSetPhantom(SimulatedPhantom::kSingleWall);
      case I::kRequestSetRoi: return session_.RequestSetRoi(RoiShape::Rectangle(20, 16, 280, 200));
      case I::kRequestSetDetectorOptions: {
        LineDetectorOptions options;
        options.sigma = 2.5;
        return session_.RequestSetDetectorOptions(options);
      }
      case I::kRequestSetSampleFrame: return session_.RequestSetSampleFrame(1);
      case I::kRequestDetectLines: return session_.RequestDetectLines();
      case I::kRequestToggleFrame: return session_.RequestToggleFrame(FirstAcceptedFrame());
      case I::kRequestCancel: return session_.RequestCancel();
      case I::kRequestSetCalibrationOptions: {
        CalibrationOptions options;
        options.use_ransac = true;
        return session_.RequestSetCalibrationOptions(options);
      }
      case I::kRequestCalibrate: return session_.RequestCalibrate();
      case I::kRequestExport:
        return session_.RequestExport(f.dir + "/exported.xml", CalibrationFileFormat::kIgstkXml);
      case I::kRequestImportCalibration: return session_.RequestImportCalibration(f.calibration);
      case I::kRequestAnnotate: return session_.RequestAnnotate(1, 160.5, 120.25, "");
      case I::kRequestExportPoints: return session_.RequestExportPoints(f.dir + "/exported_points.csv");
      case I::kRequestImportPoints: return session_.RequestImportPoints(f.points);
      case I::kRequestSetStylusTip: return session_.RequestSetStylusTip({0, 0, 150});
      case I::kRequestSetPhantomDefinition:
        return session_.RequestSetPhantomDefinition(f.phantom_definition);
      case I::kRequestSetSuggestionOptions: {
        PointTargetDetectorOptions options;
        options.sigma = 2.5;
        return session_.RequestSetSuggestionOptions(options);
      }
      default: ADD_FAILURE() << "not a request"; return false;
    }
  }

  int FirstAcceptedFrame() const {
    for (const LineRecord& r : session_.document().lines) {
      if (r.accepted) return r.frame;
    }
    return 0;
  }

  // Produces outcome `input` of the job or attempt that `from` runs, from scratch.
  void Outcome(S from, I input) {
    const Files& f = SharedFiles();
    switch (input) {
      case I::kLoadSucceeded: DriveTo(S::kLoading); Finish(); return;
      case I::kLoadFailed:
        session_.RequestLoadSequence(f.dir + "/absent.igs.mha", SimulatedPhantom::kCambridge);
        Finish();
        return;
      case I::kDetectionSucceeded: DriveTo(S::kDetecting); Finish(); return;
      case I::kDetectionFailed:
        // A thin band of speckle at the top and a consensus that must be exact: no frame
        // has a line.
        DriveTo(S::kFramesLoaded);
        session_.RequestSetRoi(RoiShape::Rectangle(10, 0, 300, 8));
        {
          LineDetectorOptions strict = session_.document().line_detector;
          strict.distance = 0.1;
          strict.fraction = 1.0;
          session_.RequestSetDetectorOptions(strict);
        }
        session_.RequestDetectLines();
        Finish();
        return;
      case I::kDetectionCancelled:
        DriveTo(S::kDetecting);
        session_.RequestCancel();
        Finish();
        return;
      case I::kFeaturesRestored:
        session_.RequestOpenSession(f.session_with_lines);
        Finish();
        return;
      case I::kCalibrationSucceeded: DriveTo(S::kCalibrating); Finish(); return;
      case I::kCalibrationFailed:
        // Translation only: the plane equations cannot determine the calibration.
        session_.RequestLoadSimulated(SmallScan(ScanProtocol::kTranslationOnly));
        Finish();
        session_.RequestDetectLines();
        Finish();
        session_.RequestCalibrate();
        Finish();
        return;
      case I::kCalibrationCancelled:
        DriveTo(S::kCalibrating);
        session_.RequestCancel();
        Finish();
        return;
      case I::kExportSucceeded: DriveTo(S::kExported); return;
      case I::kExportFailed:
        DriveTo(S::kCalibrated);
        session_.RequestExport(f.dir + "/no/such/folder/cal.xml", CalibrationFileFormat::kIgstkXml);
        return;
      case I::kImportSucceeded: DriveTo(S::kImporting); return;
      case I::kImportFailed:
        DriveTo(S::kFeaturesReady);
        session_.RequestImportCalibration(f.broken);
        return;
      default: ADD_FAILURE() << "not an outcome: " << static_cast<int>(input) << " from "
                             << static_cast<int>(from);
    }
  }

  bool HistoryHas(S from, I input, S to) const {
    for (const auto& entry : session_.machine().history()) {
      if (entry.accepted && entry.from == from && entry.input == input && entry.to == to) return true;
    }
    return false;
  }

  static bool IsRequest(I input) {
    return CalibrationSessionComponent::RejectionAdvice(S::kNoData, input).rfind("This step", 0) != 0;
  }

  SteppedJobRunner runner_;
  CalibrationSessionComponent session_;
  std::vector<SessionRejection> rejections_;
  std::map<S, std::set<I>> transient_accepts_;
};

TEST(SessionMachineTest, TheTableIsTheDesign) {
  InlineJobRunner runner;
  const CalibrationSessionComponent session_(&runner);
  std::set<std::tuple<S, I, S>> actual, expected;
  for (const auto& t : session_.machine().table()) actual.insert({t.from, t.input, t.to});
  for (const auto& [key, to] : ExpectedTable()) expected.insert({key.first, key.second, to});
  EXPECT_EQ(actual, expected);
}

TEST(SessionMachineTest, EveryTransitionIsDrivenByRealRequestsAndWork) {
  const SessionDriver names;
  const auto& session_ = names.session_;
  for (const auto& [key, to] : ExpectedTable()) {
    const auto [from, input] = key;
    SessionDriver fresh;
    if (SessionDriver::IsRequest(input)) {
      fresh.DriveTo(from);
      EXPECT_TRUE(fresh.Request(input)) << session_.machine().InputName(input) << " in "
                                        << session_.machine().StateName(from) << ": "
                                        << fresh.session_.last_error();
    } else {
      fresh.Outcome(from, input);
    }
    EXPECT_TRUE(fresh.HistoryHas(from, input, to))
        << session_.machine().StateName(from) << " --" << session_.machine().InputName(input)
        << "--> " << session_.machine().StateName(to) << " was not driven (now "
        << session_.machine().StateName(fresh.session_.state()) << ", " << fresh.session_.last_error()
        << ")";
  }
}

TEST(SessionMachineTest, EveryStateAcceptsExactlyItsInputsAndRejectsTheRest) {
  const SessionDriver names;
  const auto& session_ = names.session_;
  for (S state : kAllStates) {
    SessionDriver fresh;
    fresh.DriveTo(state);
    const bool transient = state == S::kExporting || state == S::kImporting;
    std::set<I> accepted;
    if (transient) {
      ASSERT_EQ(fresh.transient_accepts_.count(state), 1u) << session_.machine().StateName(state);
      accepted = fresh.transient_accepts_[state];
    } else {
      ASSERT_EQ(fresh.session_.state(), state) << fresh.session_.last_error();
      for (I input : AllInputs()) {
        if (fresh.session_.Accepts(input)) accepted.insert(input);
      }
    }
    for (I input : AllInputs()) {
      EXPECT_EQ(accepted.count(input) == 1, ExpectedTable().count({state, input}) == 1)
          << session_.machine().StateName(state) << " / " << session_.machine().InputName(input);
    }
    if (transient) continue;
    // Each request the state does not accept is refused, reported with advice, and
    // changes nothing.
    for (I input : AllInputs()) {
      if (!SessionDriver::IsRequest(input) || ExpectedTable().count({state, input}) == 1) continue;
      const size_t rejections = fresh.rejections_.size();
      EXPECT_FALSE(fresh.Request(input)) << session_.machine().InputName(input);
      EXPECT_EQ(fresh.session_.state(), state);
      ASSERT_EQ(fresh.rejections_.size(), rejections + 1) << session_.machine().InputName(input);
      EXPECT_EQ(fresh.rejections_.back().input, input);
      EXPECT_NE(fresh.rejections_.back().message.find("is not possible now: "), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace uscal
