#pragma once
// The acquisition component's state machine (architecture.md, "State machines"): states,
// inputs and the one transition table. Requests come from the user (GUI buttons, CLI, the
// pedal); the other inputs are outcomes the component derives from device events (the
// attempt pattern: Connecting, then ConnectSucceeded or ConnectFailed). The diagram in
// docs/state-machines/acquisition.dot is exported from this table and tested against it.
#include <functional>
#include <memory>

#include "core/statemachine/state_machine.h"

namespace uscal {

enum class AcquisitionState {
  kIdle,              // no device running
  kConnecting,        // devices started, waiting for every one to report connected
  kConnectionFailed,  // a device could not connect or gave up; devices stopped
  kConnected,         // live: frames are paired and shown, nothing recorded
  kRecording,         // continuous recording (plane phantoms)
  kCapturing,         // recording one frame per trigger (wire phantoms)
  kStopping,          // writing the frames received before the stop, then closing the file
  kSourceEnded,       // a finite source delivered everything: nothing more comes, so nothing
                      // can be recorded until the devices are started over
};

enum class AcquisitionInput {
  kRequestConnect,
  kRequestDisconnect,
  kRequestStartRecording,
  kRequestStartCapturing,
  kRequestCapture,     // a trigger: pedal, space bar, capture button
  kRequestStop,
  kConnectSucceeded,   // every device reported connected
  kConnectFailed,      // a device failed while connecting
  kDeviceFailed,       // a device gave up after connecting
  kSourceEnded,        // a finite source (playback, video file) delivered everything
  kLimitReached,       // the recording has its frames or its duration
  kRecorderFailed,     // the file could not be written
  kStopFinished,       // every frame received before the stop is written
};

using AcquisitionMachine = StateMachine<AcquisitionState, AcquisitionInput>;

// What the transitions do; the component binds its member functions. Empty functions are
// allowed (the diagram export needs no actions).
struct AcquisitionActions {
  std::function<void()> start_devices;
  std::function<void()> stop_devices;
  std::function<void()> start_recording;   // continuous
  std::function<void()> start_capturing;   // one frame per trigger
  std::function<void()> arm_capture;       // the next frame after this trigger is recorded
  std::function<void()> begin_stop;        // frames received so far are still written
  std::function<void()> end_at_limit;      // nothing more is written
  std::function<void()> finish_recording;  // close the file, report
  std::function<void()> abort_recording;   // write what is settled, close, stop devices
  std::function<void()> drop_recording;    // the recorder failed: close what there is
  std::function<void()> report_source_end;  // tell the user that nothing more will arrive
  std::function<void()> restart_devices;    // stop the devices and start them over
};

std::unique_ptr<AcquisitionMachine> MakeAcquisitionMachine(const AcquisitionActions& actions);

const char* AcquisitionStateName(AcquisitionState state);
const char* AcquisitionInputName(AcquisitionInput input);

}  // namespace uscal
