// The session's tables tell the whole truth: for every phantom kind, in every state the
// session can be driven to, every public request is sent with valid arguments, and it is
// refused as "not possible now" exactly when the table does not accept its input. A
// request the table accepts must then do its work (a refusal by the code behind an
// accepting table is the disagreement this test exists to catch), unless what it needs is
// not there (nothing to undo, no suggestion yet), which is an error, never a rejection.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/io/phantom_json.h"
#include "core/io/sequence_metafile.h"
#include "core/session/calibration_session_component.h"
#include "core/util/atomic_file.h"
#include "tests/core/session/small_scan.h"
#include "tests/core/session/stepped_job_runner.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using testing::SteppedJobRunner;
using S = SessionState;
using I = SessionInput;

// Every phantom the studio offers (the pivot has no images: it is not a session's data).
const Phantom kPhantoms[] = {Phantom::kCambridge, Phantom::kSingleWall,
                                      Phantom::kCrossWire, Phantom::kThreeWire,
                                      Phantom::kWire,      Phantom::kPointer};

// The states a request can be sent in (Exporting and Importing last only inside their own
// request).
const S kStates[] = {S::kNoData,         S::kLoading,     S::kFramesLoaded, S::kDetecting,
                     S::kFeaturesReady,  S::kCalibrating, S::kCalibrated,   S::kExported};

bool IsPlane(Phantom phantom) {
  return phantom == Phantom::kCambridge || phantom == Phantom::kSingleWall;
}

SimulationOptions SmallScan(Phantom phantom) { return testing::SmallScan(phantom, 5); }

// Files of one phantom's scan: the sequence, a points CSV of it, and files any scan may use.
struct Files {
  std::string dir, sequence, points, session, calibration, phantom_definition;
};

const Files& FilesOf(Phantom phantom) {
  static std::map<Phantom, Files> cache;
  auto it = cache.find(phantom);
  if (it != cache.end()) return it->second;
  Files f;
  f.dir = testing::TempDir(std::string("request_acceptance_") + PhantomName(phantom));
  f.sequence = f.dir + "/scan.igs.mha";
  f.points = f.dir + "/points.csv";
  f.session = f.dir + "/session.json";
  f.calibration = f.dir + "/calibration.xml";
  f.phantom_definition = f.dir + "/three_wire.json";
  WritePhantomDefinition(BuiltInThreeWirePhantom(), f.phantom_definition);
  InlineJobRunner runner;
  CalibrationSessionComponent session(&runner);
  // A plane scan is annotated as if it showed a cross-wire: the points CSV only has to be
  // of this data.
  SimulationOptions options = SmallScan(phantom);
  session.RequestLoadSimulated(options);
  WriteSequenceMetafile(*session.sequence(), f.sequence);
  if (IsPlane(phantom)) {
    session.plane().RequestDetectLines();
    session.SetAutosavePath(f.session);
    session.SetAutosavePath("");
    session.calibration().RequestCalibrate();
    session.calibration().RequestExport(f.calibration, CalibrationFileFormat::kIgstkXml);
    session.RequestSetPhantom(Phantom::kCrossWire);
  }
  const std::vector<std::string> wires = session.points().WireNames();
  EXPECT_TRUE(session.points().RequestAnnotate(2, 100.25, 80.5, wires.empty() ? "" : wires.front()))
      << session.last_error();
  EXPECT_TRUE(session.points().RequestExportPoints(f.points)) << session.last_error();
  return cache.emplace(phantom, f).first->second;
}

class Driver {
 public:
  explicit Driver(Phantom phantom) : phantom_(phantom), session_(&runner_) {
    SessionEvents events;
    events.request_rejected = [this](const SessionRejection&) { ++rejections_; };
    events.error = [this](const std::string&) { ++errors_; };
    session_.SetEvents(events);
  }

  void Finish() { runner_.Finish(); }

  // Gets into `state` through requests and real work; false when the phantom's workflow
  // has no such state (point targets are not detected).
  bool DriveTo(S state) {
    switch (state) {
      case S::kNoData:
        // The pointer's tip may come first (a pivot calibration); it carries over.
        return session_.RequestSetStylusTip({0, 0, 150});
      case S::kLoading:
        DriveTo(S::kNoData);
        return session_.RequestLoadSimulated(SmallScan(phantom_));
      case S::kFramesLoaded: DriveTo(S::kLoading); Finish(); return session_.state() == state;
      case S::kDetecting:
        if (!IsPlane(phantom_)) return false;
        DriveTo(S::kFramesLoaded);
        return session_.plane().RequestDetectLines();
      case S::kFeaturesReady:
        if (IsPlane(phantom_)) {
          DriveTo(S::kDetecting);
          Finish();
        } else {
          DriveTo(S::kFramesLoaded);
          session_.RequestSetStylusTip(session_.truth()->tip_in_stylus);
          ClickTheTruth();
        }
        return session_.state() == state;
      case S::kCalibrating:
        DriveTo(S::kFeaturesReady);
        return session_.calibration().RequestCalibrate();
      case S::kCalibrated: DriveTo(S::kCalibrating); Finish(); return session_.state() == state;
      case S::kExported:
        DriveTo(S::kCalibrated);
        return session_.calibration().RequestExport(FilesOf(phantom_).dir + "/exported.xml",
                                      CalibrationFileFormat::kIgstkXml);
      default: return false;
    }
  }

  void ClickTheTruth() {
    for (const FeatureTruth& truth : session_.truth()->features) {
      if (truth.points.empty()) continue;
      const std::string label = truth.labels.empty() ? "" : truth.labels[0];
      session_.points().RequestAnnotate(truth.frame, truth.points[0].x(), truth.points[0].y(),
                                        label);
    }
  }

  std::string Wire() const {
    const std::vector<std::string> wires = session_.points().WireNames();
    return wires.empty() ? "" : wires.front();
  }

  int FrameWithSuggestion() const {
    for (int frame = 0; frame < session_.frame_count(); ++frame) {
      if (session_.points().Suggestion(frame)) return frame;
    }
    return -1;
  }

  int FirstLineFrame() const {
    for (const LineRecord& r : session_.document().lines) {
      if (r.accepted) return r.frame;
    }
    return 0;
  }

  Phantom phantom_;
  SteppedJobRunner runner_;
  CalibrationSessionComponent session_;
  int rejections_ = 0;
  int errors_ = 0;
};

// One public request with valid arguments, the input it is, and whether what it works on is
// there (the table cannot know that there is something to undo).
struct Request {
  const char* name;
  I input;
  std::function<bool(Driver&)> send;
  std::function<bool(const Driver&)> has_what_it_needs = [](const Driver&) { return true; };
};

std::vector<Request> Requests() {
  const auto other_phantom = [](const Driver& d, bool same_workflow) {
    const bool plane = IsPlane(d.phantom_);
    if (plane == same_workflow) {
      return d.phantom_ == Phantom::kCambridge ? Phantom::kSingleWall
                                                        : Phantom::kCambridge;
    }
    return d.phantom_ == Phantom::kCrossWire ? Phantom::kPointer
                                                      : Phantom::kCrossWire;
  };
  return {
      {"RequestLoadSimulated", I::kRequestLoadSimulated,
       [](Driver& d) { return d.session_.RequestLoadSimulated(SmallScan(d.phantom_)); }},
      {"RequestLoadSequence", I::kRequestLoadSequence,
       [](Driver& d) {
         return d.session_.RequestLoadSequence(FilesOf(d.phantom_).sequence, d.phantom_);
       }},
      {"RequestOpenSession", I::kRequestOpenSession,
       [](Driver& d) {
         return d.session_.RequestOpenSession(FilesOf(Phantom::kCambridge).session);
       }},
      {"RequestSetPhantom (same workflow)", I::kRequestSetPhantom,
       [other_phantom](Driver& d) { return d.session_.RequestSetPhantom(other_phantom(d, true)); }},
      {"RequestSetPhantom (other workflow)", I::kRequestSetPhantom,
       [other_phantom](Driver& d) {
         return d.session_.RequestSetPhantom(other_phantom(d, false));
       }},
      {"RequestSetRoi", I::kRequestSetRoi,
       [](Driver& d) { return d.session_.RequestSetRoi(RoiShape::Rectangle(20, 16, 280, 200)); }},
      {"RequestSetDetectorOptions", I::kRequestSetDetectorOptions,
       [](Driver& d) {
         LineDetectorOptions options;
         options.sigma = 2.5;
         return d.session_.plane().RequestSetDetectorOptions(options);
       }},
      {"RequestSetSampleFrame", I::kRequestSetSampleFrame,
       [](Driver& d) { return d.session_.RequestSetSampleFrame(1); }},
      {"RequestRandomSampleFrame", I::kRequestSetSampleFrame,
       [](Driver& d) { return d.session_.RequestRandomSampleFrame(); }},
      {"RequestDetectLines", I::kRequestDetectLines,
       [](Driver& d) { return d.session_.plane().RequestDetectLines(); }},
      {"RequestToggleFrame", I::kRequestToggleFrame,
       [](Driver& d) { return d.session_.plane().RequestToggleFrame(d.FirstLineFrame()); }},
      {"RequestCancel", I::kRequestCancel, [](Driver& d) { return d.session_.RequestCancel(); }},
      {"RequestSetCalibrationOptions", I::kRequestSetCalibrationOptions,
       [](Driver& d) {
         CalibrationOptions options;
         options.use_ransac = true;
         return d.session_.calibration().RequestSetCalibrationOptions(options);
       }},
      {"RequestCalibrate", I::kRequestCalibrate,
       [](Driver& d) { return d.session_.calibration().RequestCalibrate(); }},
      {"RequestExport", I::kRequestExport,
       [](Driver& d) {
         return d.session_.calibration().RequestExport(FilesOf(d.phantom_).dir + "/exported.xml",
                                         CalibrationFileFormat::kIgstkXml);
       }},
      {"RequestImportCalibration", I::kRequestImportCalibration,
       [](Driver& d) {
         return d.session_.calibration().RequestImportCalibration(
             FilesOf(Phantom::kCambridge).calibration);
       }},
      {"RequestAnnotate", I::kRequestAnnotate,
       [](Driver& d) { return d.session_.points().RequestAnnotate(1, 160.5, 120.25, d.Wire()); }},
      {"RequestAcceptSuggestion", I::kRequestAnnotate,
       [](Driver& d) {
         if (!d.Wire().empty()) d.session_.points().RequestSetWire(0, d.Wire());
         return d.session_.points().RequestAcceptSuggestion(d.FrameWithSuggestion());
       },
       [](const Driver& d) { return d.FrameWithSuggestion() >= 0; }},
      {"RequestSkipFrame", I::kRequestAnnotate,
       [](Driver& d) { return d.session_.points().RequestSkipFrame(3); }},
      {"RequestClearFrame", I::kRequestAnnotate,
       [](Driver& d) { return d.session_.points().RequestClearFrame(3); }},
      {"RequestUndo", I::kRequestAnnotate,
       [](Driver& d) { return d.session_.points().RequestUndo(); },
       [](const Driver& d) { return d.session_.points().CanUndo(); }},
      {"RequestRedo", I::kRequestAnnotate,
       [](Driver& d) { return d.session_.points().RequestRedo(); },
       [](const Driver& d) { return d.session_.points().CanRedo(); }},
      {"RequestSetWire", I::kRequestAnnotate,
       [](Driver& d) { return d.session_.points().RequestSetWire(0, d.Wire()); }},
      {"RequestExportPoints", I::kRequestExportPoints,
       [](Driver& d) {
         return d.session_.points().RequestExportPoints(FilesOf(d.phantom_).dir +
                                                        "/exported_points.csv");
       }},
      {"RequestImportPoints", I::kRequestImportPoints,
       [](Driver& d) {
         return d.session_.points().RequestImportPoints(FilesOf(d.phantom_).points);
       }},
      {"RequestSetStylusTip", I::kRequestSetStylusTip,
       [](Driver& d) { return d.session_.RequestSetStylusTip({0, 0, 150}); }},
      {"RequestSetPhantomDefinition", I::kRequestSetPhantomDefinition,
       [](Driver& d) {
         return d.session_.RequestSetPhantomDefinition(FilesOf(d.phantom_).phantom_definition);
       }},
      {"RequestSetSuggestionOptions", I::kRequestSetSuggestionOptions,
       [](Driver& d) {
         PointTargetDetectorOptions options;
         options.sigma = 2.5;
         return d.session_.points().RequestSetSuggestionOptions(options);
       }},
  };
}

class RequestAcceptanceTest : public ::testing::TestWithParam<Phantom> {};

TEST_P(RequestAcceptanceTest, EveryRequestIsRefusedExactlyWhenTheTableRefusesIt) {
  const Phantom phantom = GetParam();
  const std::vector<Request> requests = Requests();
  for (S state : kStates) {
    auto driver = std::make_unique<Driver>(phantom);
    if (!driver->DriveTo(state)) {
      ASSERT_FALSE(IsPlane(phantom) && state != S::kDetecting)
          << "a plane phantom reaches every state: " << driver->session_.last_error();
      continue;
    }
    ASSERT_EQ(driver->session_.state(), state) << driver->session_.last_error();
    const std::string where = std::string(PhantomName(phantom)) + ", " +
                              SessionStateName(state) + ": ";
    for (const Request& request : requests) {
      const bool accepts = driver->session_.Accepts(request.input);
      const bool has_what_it_needs = request.has_what_it_needs(*driver);
      const int rejections = driver->rejections_;
      const int errors = driver->errors_;
      const bool done = request.send(*driver);
      const bool rejected = driver->rejections_ > rejections;
      EXPECT_EQ(rejected, !accepts) << where << request.name;
      if (accepts && has_what_it_needs) {
        EXPECT_TRUE(done) << where << request.name << " is accepted by the table but refused: "
                          << driver->session_.last_error();
      }
      if (accepts && !done) {
        EXPECT_GT(driver->errors_, errors) << where << request.name << " failed silently";
      }
      // An accepted request changed the session: start again from the state.
      if (accepts) {
        driver = std::make_unique<Driver>(phantom);
        ASSERT_TRUE(driver->DriveTo(state));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPhantom, RequestAcceptanceTest, ::testing::ValuesIn(kPhantoms),
                         [](const ::testing::TestParamInfo<Phantom>& param) {
                           std::string name = PhantomName(param.param);
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace uscal
