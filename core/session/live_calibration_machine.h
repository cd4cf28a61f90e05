#pragma once
// The live calibration's machine (issue 20; docs/state-machines/LiveCalibration.svg):
//
//   Idle --RequestStart--> Collecting --SolveDue--> Solving --SolveFinished--> Collecting
//   Collecting/Solving --RequestStop--> Stopping --AllSolved--> Stopped
//   Stopped --RequestStart--> Collecting (a new run); Stopped --RequestReset--> Idle
//
// Frames are taken while Collecting and Solving (a frame that arrives during a solve waits
// for the next one, it is never dropped), and so are confirmations of the cross-wire's
// suggestions (the pedal, the space bar; also while Stopping, for the frames taken before
// the stop); options change only in Idle and Stopped.
#include <string>
#include <utility>
#include <vector>

#include "core/statemachine/state_machine.h"

namespace uscal {

enum class LiveState { kIdle, kCollecting, kSolving, kStopping, kStopped };

enum class LiveInput {
  kRequestSetOptions,
  kRequestStart,
  kRequestAddFrame,
  kRequestStop,
  kRequestReset,
  kRequestConfirmSuggestion,
  // Outcomes: enough new frames or time for a solve; a solve ended (with a calibration or
  // without); the last solve after a stop ended.
  kSolveDue,
  kSolveFinished,
  kAllSolved,
};
constexpr LiveInput kLastLiveInput = LiveInput::kAllSolved;

using LiveMachine = StateMachine<LiveState, LiveInput>;

std::vector<std::pair<LiveState, std::string>> LiveStateNames();
std::vector<std::pair<LiveInput, std::string>> LiveInputNames();
std::string LiveStateName(LiveState state);
std::string LiveInputName(LiveInput input);
// True for the inputs a caller sends (the others are outcomes of the component's own work).
bool IsLiveRequest(LiveInput input);

// A request the current state does not accept, with what to do instead, in words.
struct LiveRejection {
  LiveState state;
  LiveInput input;
  std::string message;  // "Adding a frame is not possible now: start the live calibration."
};
std::string LiveRejectionMessage(LiveState state, LiveInput input);

}  // namespace uscal
