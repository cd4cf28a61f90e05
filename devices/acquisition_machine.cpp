#include "devices/acquisition_machine.h"

namespace uscal {

namespace {
using S = AcquisitionState;
using I = AcquisitionInput;

const std::vector<std::pair<S, std::string>>& StateNames() {
  static const std::vector<std::pair<S, std::string>> names = {
      {S::kIdle, "Idle"},
      {S::kConnecting, "Connecting"},
      {S::kConnectionFailed, "ConnectionFailed"},
      {S::kConnected, "Connected"},
      {S::kRecording, "Recording"},
      {S::kCapturing, "Capturing"},
      {S::kStopping, "Stopping"},
      {S::kSourceEnded, "SourceEnded"},
  };
  return names;
}

const std::vector<std::pair<I, std::string>>& InputNames() {
  static const std::vector<std::pair<I, std::string>> names = {
      {I::kRequestConnect, "RequestConnect"},
      {I::kRequestDisconnect, "RequestDisconnect"},
      {I::kRequestStartRecording, "RequestStartRecording"},
      {I::kRequestStartCapturing, "RequestStartCapturing"},
      {I::kRequestCapture, "RequestCapture"},
      {I::kRequestStop, "RequestStop"},
      {I::kConnectSucceeded, "ConnectSucceeded"},
      {I::kConnectFailed, "ConnectFailed"},
      {I::kDeviceFailed, "DeviceFailed"},
      {I::kSourceEnded, "SourceEnded"},
      {I::kLimitReached, "LimitReached"},
      {I::kRecorderFailed, "RecorderFailed"},
      {I::kStopFinished, "StopFinished"},
  };
  return names;
}

template <typename T>
const char* Find(const std::vector<std::pair<T, std::string>>& names, T value) {
  for (const auto& [key, name] : names) {
    if (key == value) return name.c_str();
  }
  return "?";
}
}  // namespace

const char* AcquisitionStateName(AcquisitionState state) { return Find(StateNames(), state); }
const char* AcquisitionInputName(AcquisitionInput input) { return Find(InputNames(), input); }

std::unique_ptr<AcquisitionMachine> MakeAcquisitionMachine(const AcquisitionActions& a) {
  // The end of a finite source is a state in which recording is refused (nothing more can
  // arrive); a recording under way when it ends is written to its last frame first, and the
  // component returns to SourceEnded after it (FinishRecording pushes SourceEnded again).
  // A trigger while merely live is an invalid request.
  std::vector<AcquisitionMachine::Transition> table = {
      {S::kIdle, I::kRequestConnect, S::kConnecting, a.start_devices},

      {S::kConnecting, I::kConnectSucceeded, S::kConnected, nullptr},
      {S::kConnecting, I::kConnectFailed, S::kConnectionFailed, a.stop_devices},
      {S::kConnecting, I::kRequestDisconnect, S::kIdle, a.stop_devices},
      {S::kConnecting, I::kSourceEnded, S::kSourceEnded, a.report_source_end},

      {S::kConnectionFailed, I::kRequestConnect, S::kConnecting, a.start_devices},
      {S::kConnectionFailed, I::kRequestDisconnect, S::kIdle, nullptr},

      {S::kConnected, I::kRequestStartRecording, S::kRecording, a.start_recording},
      {S::kConnected, I::kRequestStartCapturing, S::kCapturing, a.start_capturing},
      {S::kConnected, I::kRequestDisconnect, S::kIdle, a.stop_devices},
      {S::kConnected, I::kDeviceFailed, S::kConnectionFailed, a.stop_devices},
      {S::kConnected, I::kSourceEnded, S::kSourceEnded, a.report_source_end},

      {S::kRecording, I::kRequestStop, S::kStopping, a.begin_stop},
      {S::kRecording, I::kSourceEnded, S::kStopping, a.begin_stop},
      {S::kRecording, I::kLimitReached, S::kStopping, a.end_at_limit},
      {S::kRecording, I::kRecorderFailed, S::kConnected, a.drop_recording},
      {S::kRecording, I::kDeviceFailed, S::kConnectionFailed, a.abort_recording},

      {S::kCapturing, I::kRequestCapture, S::kCapturing, a.arm_capture},
      {S::kCapturing, I::kRequestStop, S::kStopping, a.begin_stop},
      {S::kCapturing, I::kSourceEnded, S::kStopping, a.begin_stop},
      {S::kCapturing, I::kLimitReached, S::kStopping, a.end_at_limit},
      {S::kCapturing, I::kRecorderFailed, S::kConnected, a.drop_recording},
      {S::kCapturing, I::kDeviceFailed, S::kConnectionFailed, a.abort_recording},

      {S::kStopping, I::kStopFinished, S::kConnected, a.finish_recording},
      {S::kStopping, I::kRecorderFailed, S::kConnected, a.drop_recording},
      {S::kStopping, I::kDeviceFailed, S::kConnectionFailed, a.abort_recording},
      {S::kStopping, I::kSourceEnded, S::kStopping, nullptr},

      {S::kSourceEnded, I::kRequestConnect, S::kConnecting, a.restart_devices},
      {S::kSourceEnded, I::kRequestDisconnect, S::kIdle, a.stop_devices},
      {S::kSourceEnded, I::kDeviceFailed, S::kConnectionFailed, a.stop_devices},
      {S::kSourceEnded, I::kSourceEnded, S::kSourceEnded, nullptr},  // a second source ends
  };
  return std::make_unique<AcquisitionMachine>("acquisition", S::kIdle, StateNames(), InputNames(),
                                              std::move(table));
}

}  // namespace uscal
