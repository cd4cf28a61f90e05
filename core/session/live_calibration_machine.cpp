#include "core/session/live_calibration_machine.h"

namespace uscal {

std::vector<std::pair<LiveState, std::string>> LiveStateNames() {
  return {{LiveState::kIdle, "Idle"},
          {LiveState::kCollecting, "Collecting"},
          {LiveState::kSolving, "Solving"},
          {LiveState::kStopping, "Stopping"},
          {LiveState::kStopped, "Stopped"}};
}

std::vector<std::pair<LiveInput, std::string>> LiveInputNames() {
  return {{LiveInput::kRequestSetOptions, "RequestSetOptions"},
          {LiveInput::kRequestStart, "RequestStart"},
          {LiveInput::kRequestAddFrame, "RequestAddFrame"},
          {LiveInput::kRequestStop, "RequestStop"},
          {LiveInput::kRequestReset, "RequestReset"},
          {LiveInput::kRequestConfirmSuggestion, "RequestConfirmSuggestion"},
          {LiveInput::kSolveDue, "SolveDue"},
          {LiveInput::kSolveFinished, "SolveFinished"},
          {LiveInput::kAllSolved, "AllSolved"}};
}

namespace {

template <typename T>
std::string NameOf(const std::vector<std::pair<T, std::string>>& names, T value) {
  for (const auto& [key, name] : names) {
    if (key == value) return name;
  }
  return "?";
}

}  // namespace

std::string LiveStateName(LiveState state) { return NameOf(LiveStateNames(), state); }
std::string LiveInputName(LiveInput input) { return NameOf(LiveInputNames(), input); }

bool IsLiveRequest(LiveInput input) {
  switch (input) {
    case LiveInput::kRequestSetOptions:
    case LiveInput::kRequestStart:
    case LiveInput::kRequestAddFrame:
    case LiveInput::kRequestStop:
    case LiveInput::kRequestReset:
    case LiveInput::kRequestConfirmSuggestion: return true;
    case LiveInput::kSolveDue:
    case LiveInput::kSolveFinished:
    case LiveInput::kAllSolved: return false;
  }
  return false;
}

std::string LiveRejectionMessage(LiveState state, LiveInput input) {
  const bool running = state == LiveState::kCollecting || state == LiveState::kSolving;
  std::string what;
  switch (input) {
    case LiveInput::kRequestSetOptions: what = "Changing the settings"; break;
    case LiveInput::kRequestStart: what = "Starting"; break;
    case LiveInput::kRequestAddFrame: what = "Adding a frame"; break;
    case LiveInput::kRequestStop: what = "Stopping"; break;
    case LiveInput::kRequestReset: what = "Resetting"; break;
    case LiveInput::kRequestConfirmSuggestion: what = "Confirming a suggestion"; break;
    default: what = LiveInputName(input); break;
  }
  std::string instead;
  if (running) {
    instead = "the live calibration is running: stop it first";
  } else if (state == LiveState::kStopping) {
    instead = "the last solve is finishing: wait for it";
  } else if (state == LiveState::kIdle) {
    instead = "start the live calibration first";
  } else {
    instead = "the run has stopped: start a new one or reset";
  }
  return what + " is not possible now (" + LiveStateName(state) + "): " + instead + ".";
}

}  // namespace uscal
