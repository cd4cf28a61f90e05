#include "core/statemachine/state_machine.h"

#include <gtest/gtest.h>

namespace uscal {
namespace {

enum class DoorState { kClosed, kOpening, kOpen, kJammed };
enum class DoorInput { kOpen, kSucceeded, kFailed, kClose };

struct Door {
  bool motor_works = true;
  int attempts = 0;
  StateMachine<DoorState, DoorInput> machine{
      "Door",
      DoorState::kClosed,
      {{DoorState::kClosed, "Closed"},
       {DoorState::kOpening, "Opening"},
       {DoorState::kOpen, "Open"},
       {DoorState::kJammed, "Jammed"}},
      {{DoorInput::kOpen, "Open"},
       {DoorInput::kSucceeded, "Succeeded"},
       {DoorInput::kFailed, "Failed"},
       {DoorInput::kClose, "Close"}},
      {{DoorState::kClosed, DoorInput::kOpen, DoorState::kOpening, [this] { AttemptOpen(); }},
       {DoorState::kOpening, DoorInput::kSucceeded, DoorState::kOpen, nullptr},
       {DoorState::kOpening, DoorInput::kFailed, DoorState::kJammed, nullptr},
       {DoorState::kOpen, DoorInput::kClose, DoorState::kClosed, nullptr},
       {DoorState::kJammed, DoorInput::kClose, DoorState::kClosed, nullptr}}};

  // The attempt pattern: the action pushes the outcome as an input.
  void AttemptOpen() {
    ++attempts;
    machine.Process(motor_works ? DoorInput::kSucceeded : DoorInput::kFailed);
  }
};

TEST(StateMachineTest, AttemptPatternQueuesTheOutcome) {
  Door door;
  EXPECT_TRUE(door.machine.Process(DoorInput::kOpen));
  EXPECT_EQ(door.machine.state(), DoorState::kOpen);
  EXPECT_EQ(door.attempts, 1);
  ASSERT_EQ(door.machine.history().size(), 2u);
  EXPECT_EQ(door.machine.history()[0].to, DoorState::kOpening);
}

TEST(StateMachineTest, FailureIsAState) {
  Door door;
  door.motor_works = false;
  door.machine.Process(DoorInput::kOpen);
  EXPECT_EQ(door.machine.state(), DoorState::kJammed);
  EXPECT_TRUE(door.machine.Process(DoorInput::kClose));
  EXPECT_EQ(door.machine.state(), DoorState::kClosed);
}

TEST(StateMachineTest, InvalidInputIsRejectedReportedAndChangesNothing) {
  Door door;
  std::string rejected;
  door.machine.SetRejectionObserver([&](DoorState s, DoorInput i) {
    rejected = door.machine.StateName(s) + "/" + door.machine.InputName(i);
  });
  std::vector<std::string> lines;
  LogSink previous = SetLogSink([&](LogLevel, const std::string& line) { lines.push_back(line); });
  EXPECT_FALSE(door.machine.Process(DoorInput::kClose));
  SetLogSink(previous);
  EXPECT_EQ(door.machine.state(), DoorState::kClosed);
  EXPECT_EQ(rejected, "Closed/Close");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "Door: rejected input Close in state Closed");
  EXPECT_FALSE(door.machine.history().back().accepted);
}

TEST(StateMachineTest, AcceptsTellsWhatIsValidNow) {
  Door door;
  EXPECT_TRUE(door.machine.Accepts(DoorInput::kOpen));
  EXPECT_FALSE(door.machine.Accepts(DoorInput::kClose));
}

TEST(StateMachineTest, TransitionObserverSeesEveryTransition) {
  Door door;
  int count = 0;
  door.machine.SetTransitionObserver([&](DoorState, DoorInput, DoorState) { ++count; });
  door.machine.Process(DoorInput::kOpen);
  door.machine.Process(DoorInput::kClose);
  EXPECT_EQ(count, 3);
}

TEST(StateMachineTest, DuplicateTransitionIsAProgrammingError) {
  using M = StateMachine<DoorState, DoorInput>;
  EXPECT_THROW(M("Bad", DoorState::kClosed, {{DoorState::kClosed, "Closed"}, {DoorState::kOpen, "Open"}},
                 {{DoorInput::kOpen, "Open"}},
                 {{DoorState::kClosed, DoorInput::kOpen, DoorState::kOpen, nullptr},
                  {DoorState::kClosed, DoorInput::kOpen, DoorState::kClosed, nullptr}}),
               std::logic_error);
  EXPECT_THROW(M("Unnamed", DoorState::kClosed, {{DoorState::kClosed, "Closed"}}, {{DoorInput::kOpen, "Open"}},
                 {{DoorState::kClosed, DoorInput::kOpen, DoorState::kOpen, nullptr}}),
               std::logic_error);
}

TEST(StateMachineTest, DotAndScxmlListEveryTransition) {
  Door door;
  const std::string dot = door.machine.ToDot();
  EXPECT_NE(dot.find("digraph \"Door\""), std::string::npos);
  EXPECT_NE(dot.find("\"Opening\" -> \"Jammed\" [label=\"Failed\"]"), std::string::npos);
  EXPECT_NE(dot.find("__start -> \"Closed\""), std::string::npos);
  const std::string scxml = door.machine.ToScxml();
  EXPECT_NE(scxml.find("initial=\"Closed\""), std::string::npos);
  EXPECT_NE(scxml.find("<transition event=\"Close\" target=\"Closed\"/>"), std::string::npos);
}

}  // namespace
}  // namespace uscal
