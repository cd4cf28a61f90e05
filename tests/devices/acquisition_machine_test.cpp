#include "devices/acquisition_machine.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "devices/acquisition_component.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using S = AcquisitionState;
using I = AcquisitionInput;

const std::vector<S> kStates = {S::kIdle,      S::kConnecting, S::kConnectionFailed,
                                S::kConnected, S::kRecording,  S::kCapturing,
                                S::kStopping,  S::kSourceEnded};
const std::vector<I> kInputs = {
    I::kRequestConnect,    I::kRequestDisconnect, I::kRequestStartRecording, I::kRequestStartCapturing,
    I::kRequestCapture,    I::kRequestStop,       I::kConnectSucceeded,      I::kConnectFailed,
    I::kDeviceFailed,      I::kSourceEnded,       I::kLimitReached,          I::kRecorderFailed,
    I::kStopFinished};

// Each action appends its name, so a test sees what a transition did.
struct Recorded {
  std::vector<std::string> actions;
  AcquisitionActions Actions() {
    auto log = [this](const char* name) { return [this, name] { actions.push_back(name); }; };
    AcquisitionActions a;
    a.start_devices = log("start_devices");
    a.stop_devices = log("stop_devices");
    a.start_recording = log("start_recording");
    a.start_capturing = log("start_capturing");
    a.arm_capture = log("arm_capture");
    a.begin_stop = log("begin_stop");
    a.end_at_limit = log("end_at_limit");
    a.finish_recording = log("finish_recording");
    a.abort_recording = log("abort_recording");
    a.drop_recording = log("drop_recording");
    a.report_source_end = log("report_source_end");
    a.restart_devices = log("restart_devices");
    return a;
  }
};

// Drives a fresh machine from Idle into `target` by a known path.
void Reach(AcquisitionMachine* m, S target) {
  const std::map<S, std::vector<I>> paths = {
      {S::kIdle, {}},
      {S::kConnecting, {I::kRequestConnect}},
      {S::kConnectionFailed, {I::kRequestConnect, I::kConnectFailed}},
      {S::kConnected, {I::kRequestConnect, I::kConnectSucceeded}},
      {S::kRecording, {I::kRequestConnect, I::kConnectSucceeded, I::kRequestStartRecording}},
      {S::kCapturing, {I::kRequestConnect, I::kConnectSucceeded, I::kRequestStartCapturing}},
      {S::kStopping,
       {I::kRequestConnect, I::kConnectSucceeded, I::kRequestStartRecording, I::kRequestStop}},
      {S::kSourceEnded, {I::kRequestConnect, I::kConnectSucceeded, I::kSourceEnded}},
  };
  for (I input : paths.at(target)) ASSERT_TRUE(m->Process(input));
  ASSERT_EQ(m->state(), target);
}

TEST(AcquisitionMachineTest, EveryStateAndInputHasAName) {
  for (S s : kStates) EXPECT_STRNE(AcquisitionStateName(s), "?");
  for (I i : kInputs) EXPECT_STRNE(AcquisitionInputName(i), "?");
}

TEST(AcquisitionMachineTest, EveryTransitionGoesWhereTheTableSaysAndRunsItsAction) {
  Recorded unused;
  const auto reference = MakeAcquisitionMachine(unused.Actions());
  for (const auto& t : reference->table()) {
    Recorded recorded;
    const auto m = MakeAcquisitionMachine(recorded.Actions());
    Reach(m.get(), t.from);
    recorded.actions.clear();
    EXPECT_TRUE(m->Process(t.input)) << m->StateName(t.from) << " " << m->InputName(t.input);
    EXPECT_EQ(m->state(), t.to);
    EXPECT_EQ(recorded.actions.size(), t.action ? 1u : 0u);
  }
}

TEST(AcquisitionMachineTest, EveryOtherInputIsRejectedWithoutChange) {
  Recorded unused;
  const auto reference = MakeAcquisitionMachine(unused.Actions());
  std::set<std::pair<S, I>> valid;
  for (const auto& t : reference->table()) valid.insert({t.from, t.input});
  int rejected_count = 0;
  for (S s : kStates) {
    for (I i : kInputs) {
      if (valid.count({s, i})) continue;
      Recorded recorded;
      const auto m = MakeAcquisitionMachine(recorded.Actions());
      Reach(m.get(), s);
      recorded.actions.clear();
      bool rejected = false;
      m->SetRejectionObserver([&](S, I) { rejected = true; });
      EXPECT_FALSE(m->Process(i)) << m->StateName(s) << " accepted " << m->InputName(i);
      EXPECT_TRUE(rejected);
      EXPECT_EQ(m->state(), s);
      EXPECT_TRUE(recorded.actions.empty());
      ++rejected_count;
    }
  }
  EXPECT_GT(rejected_count, 50);
}

TEST(AcquisitionMachineTest, TheRequestsThatMatterAreRejectedWhereTheyMustBe) {
  Recorded recorded;
  const auto m = MakeAcquisitionMachine(recorded.Actions());
  EXPECT_FALSE(m->Process(I::kRequestStartRecording)) << "recording before connecting";
  Reach(m.get(), S::kConnected);
  EXPECT_FALSE(m->Process(I::kRequestCapture)) << "a trigger while not capturing";
  ASSERT_TRUE(m->Process(I::kRequestStartRecording));
  EXPECT_FALSE(m->Process(I::kRequestDisconnect)) << "disconnecting in the middle of a recording";
  EXPECT_FALSE(m->Process(I::kRequestStartCapturing)) << "a second recording";
}

TEST(AcquisitionMachineTest, TheEndOfASourceIsAStateThatRefusesEveryRecordingRequest) {
  for (S live : {S::kConnecting, S::kConnected}) {
    Recorded recorded;
    const auto m = MakeAcquisitionMachine(recorded.Actions());
    Reach(m.get(), live);
    recorded.actions.clear();
    ASSERT_TRUE(m->Process(I::kSourceEnded));
    EXPECT_EQ(m->state(), S::kSourceEnded) << "from " << m->StateName(live);
    EXPECT_EQ(recorded.actions, std::vector<std::string>{"report_source_end"});
    for (I request : {I::kRequestStartRecording, I::kRequestStartCapturing, I::kRequestCapture,
                      I::kRequestStop}) {
      EXPECT_FALSE(m->Process(request)) << m->InputName(request) << " after the end";
      EXPECT_EQ(m->state(), S::kSourceEnded);
    }
    EXPECT_TRUE(m->Process(I::kSourceEnded)) << "a second source ending changes nothing";
    EXPECT_EQ(m->state(), S::kSourceEnded);
  }
  Recorded recorded;
  const auto again = MakeAcquisitionMachine(recorded.Actions());
  Reach(again.get(), S::kSourceEnded);
  ASSERT_TRUE(again->Process(I::kRequestConnect));
  EXPECT_EQ(again->state(), S::kConnecting) << "connecting again starts the devices over";
  EXPECT_EQ(recorded.actions.back(), "restart_devices");
  const auto leave = MakeAcquisitionMachine(recorded.Actions());
  Reach(leave.get(), S::kSourceEnded);
  ASSERT_TRUE(leave->Process(I::kRequestDisconnect));
  EXPECT_EQ(leave->state(), S::kIdle);
  EXPECT_EQ(recorded.actions.back(), "stop_devices");
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The committed diagrams are exported from the running table; when the table changes, the
// test writes the new text next to the build's test output so it can be copied over.
void ExpectCommittedDiagram(const std::string& name, const std::string& current,
                            const std::string& fresh_dir) {
  const std::string committed_path = std::string(USCAL_SOURCE_DIR) + "/docs/state-machines/" + name;
  const std::string committed = ReadText(committed_path);
  if (committed != current) {
    const std::string fresh = fresh_dir + "/" + name;
    std::ofstream(fresh) << current;
    ADD_FAILURE() << committed_path << " differs from the running table; the current diagram is in "
                  << fresh;
  }
}

TEST(AcquisitionMachineTest, CommittedDiagramsMatchTheRunningTable) {
  const std::string fresh_dir = testing::TempDir("acquisition_diagram");
  ExpectCommittedDiagram("acquisition.dot", AcquisitionComponent::DiagramDot(), fresh_dir);
  ExpectCommittedDiagram("acquisition.scxml", AcquisitionComponent::DiagramScxml(), fresh_dir);
}

}  // namespace
}  // namespace uscal
