#include "devices/acquisition_component.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "core/io/sequence_metafile.h"
#include "devices/igtl_client.h"
#include "devices/igtl_messages.h"
#include "devices/manual_trigger.h"
#include "devices/sequence_playback.h"
#include "tests/devices/igtl_test_server.h"
#include "tests/test_support.h"

namespace uscal {
namespace {

using S = AcquisitionState;
using I = AcquisitionInput;

// Analytic probe motion: steady rotation about z, steady translation.
Eigen::Matrix4d TrueProbePose(double t) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.topRightCorner<3, 1>() = Eigen::Vector3d(5 + 20 * t, -3 * t, 100);
  return pose;
}

// Images only, stamped i / rate.
TrackedSequence VideoSequence(int frames, double rate) {
  TrackedSequence sequence;
  sequence.width = 32;
  sequence.height = 24;
  for (int i = 0; i < frames; ++i) {
    TrackedFrame frame;
    frame.image = testing::PatternImage(32, 24, i);
    frame.timestamp = i / rate;
    frame.frame_number = i;
    sequence.frames.push_back(frame);
  }
  return sequence;
}

// Tracker samples of TrueProbePose from t0 to t1, skipping the times in [gap_from, gap_to).
TrackedSequence TrackerSequence(double t0, double t1, double rate, double gap_from = 1e9,
                                double gap_to = 1e9) {
  TrackedSequence sequence;
  sequence.orientation = "XX";
  for (int j = 0; t0 + j / rate <= t1 + 1e-9; ++j) {
    const double t = t0 + j / rate;
    if (t >= gap_from && t < gap_to) continue;
    TrackedFrame frame;
    frame.timestamp = t;
    frame.SetTransform(kTrackerFromProbe, TrueProbePose(t));
    sequence.frames.push_back(frame);
  }
  return sequence;
}

std::shared_ptr<SequencePlayback> Play(const std::string& name, TrackedSequence sequence, double speed,
                                       bool images) {
  PlaybackOptions options;
  options.speed = speed;
  options.deliver_images = images;
  options.deliver_poses = !images;
  return std::make_shared<SequencePlayback>(name, "MF", [sequence] { return sequence; }, options);
}

// A 20 Hz video and a 20 Hz tracker lasting `seconds`, played at `speed`, and a trigger.
std::vector<std::shared_ptr<Device>> VideoTrackerAndTrigger(double seconds, double speed,
                                                            std::shared_ptr<Device> trigger) {
  const int frames = static_cast<int>(std::lround(seconds * 20));
  return {Play("video", VideoSequence(frames, 20), speed, true),
          Play("tracker", TrackerSequence(0, seconds + 0.1, 20), speed, false), std::move(trigger)};
}

RecordingOptions Recording(const std::string& test, int max_frames = 0) {
  RecordingOptions recording;
  recording.path = testing::TempDir(test) + "/out.igs.mha";
  recording.max_frames = max_frames;
  return recording;
}

// Everything the observer saw, for assertions after the fact.
struct Seen {
  std::mutex mutex;
  std::vector<std::pair<S, I>> rejected;
  std::vector<std::string> messages;
  std::atomic<int> frames{0};
  AcquisitionObserver Observer() {
    AcquisitionObserver o;
    o.on_rejected = [this](S s, I i) {
      std::lock_guard<std::mutex> lock(mutex);
      rejected.emplace_back(s, i);
    };
    o.on_message = [this](const std::string& line) {
      std::lock_guard<std::mutex> lock(mutex);
      messages.push_back(line);
    };
    o.on_frame = [this](const TrackedFrame&) { ++frames; };
    return o;
  }
  bool Rejected(I input) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& r : rejected) {
      if (r.second == input) return true;
    }
    return false;
  }
  bool SaidSomethingWith(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const std::string& m : messages) {
      if (m.find(text) != std::string::npos) return true;
    }
    return false;
  }
};

// Waits until `done` or the timeout; the component works on its own thread meanwhile.
bool Eventually(const std::function<bool()>& done, double timeout_s = 10) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

// After a recording: back to live, or on to SourceEnded when the short source ended meanwhile.
bool LiveAgain(const AcquisitionComponent& component) {
  return component.WaitForState({S::kConnected, S::kSourceEnded}, 10).has_value();
}

TEST(AcquisitionComponentTest, RecordsFramesWithThePoseInterpolatedAtEachImage) {
  Seen seen;
  AcquisitionComponent component(
      AcquisitionOptions{},
      {Play("video", VideoSequence(40, 20), 4, true), Play("tracker", TrackerSequence(0, 2.1, 33), 4, false)},
      seen.Observer());
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  const RecordingOptions recording = Recording("acquisition_interpolates", 12);
  component.RequestStartRecording(recording);
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kRecording; }));
  ASSERT_TRUE(LiveAgain(component));
  EXPECT_EQ(component.stats().frames_recorded, 12);

  const TrackedSequence written = ReadSequenceMetafile(recording.path);
  ASSERT_EQ(written.frames.size(), 12u);
  EXPECT_EQ(written.width, 32);
  for (const TrackedFrame& frame : written.frames) {
    const auto pose = frame.Pose(kTrackerFromProbe);
    ASSERT_TRUE(pose) << "frame at " << frame.timestamp;
    // The tracker sampled at 33 Hz, the images at 20 Hz: every pose is an interpolation.
    EXPECT_MATRIX_NEAR(*pose, TrueProbePose(frame.timestamp), 1e-4);
    const GrayImage expected = testing::PatternImage(32, 24, static_cast<int>(*frame.frame_number));
    EXPECT_EQ(std::memcmp(frame.image.data(), expected.data(), expected.size_bytes()), 0);
  }
  EXPECT_TRUE(seen.SaidSomethingWith("holds 12 frames"));
}

TEST(AcquisitionComponentTest, TheVideoOffsetShiftsWhereThePoseIsLookedUp) {
  AcquisitionOptions options;
  options.video_time_offset_s = 0.05;
  AcquisitionComponent component(
      options, {Play("video", VideoSequence(30, 20), 4, true), Play("tracker", TrackerSequence(0, 1.7, 50), 4, false)});
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  const RecordingOptions recording = Recording("acquisition_offset", 8);
  component.RequestStartRecording(recording);
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kRecording; }));
  ASSERT_TRUE(LiveAgain(component));
  const TrackedSequence written = ReadSequenceMetafile(recording.path);
  ASSERT_EQ(written.frames.size(), 8u);
  for (const TrackedFrame& frame : written.frames) {
    // The frame keeps the raw video time as its unfiltered timestamp.
    ASSERT_TRUE(frame.unfiltered_timestamp);
    EXPECT_NEAR(frame.timestamp, *frame.unfiltered_timestamp + 0.05, 1e-6);
    EXPECT_MATRIX_NEAR(*frame.Pose(kTrackerFromProbe), TrueProbePose(frame.timestamp), 1e-4);
  }
}

TEST(AcquisitionComponentTest, FramesInATrackerGapAreInvalidNotInvented) {
  // At twice real time: the recording must start before the gap does, 0.3 s of wall-clock
  // time after connecting (0.15 s at four times, which a loaded machine can miss).
  AcquisitionComponent component(
      AcquisitionOptions{},
      {Play("video", VideoSequence(40, 20), 2, true),
       Play("tracker", TrackerSequence(0, 2.1, 50, 0.6, 1.2), 2, false)});
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  const RecordingOptions recording = Recording("acquisition_gap");
  component.RequestStartRecording(recording);
  ASSERT_EQ(component.WaitForState({S::kStopping}, 10), S::kStopping) << "the video ends";
  ASSERT_EQ(component.WaitForState({S::kSourceEnded}, 10), S::kSourceEnded);
  const TrackedSequence written = ReadSequenceMetafile(recording.path);
  ASSERT_GE(written.frames.size(), 20u);
  int invalid = 0;
  for (const TrackedFrame& frame : written.frames) {
    const FrameTransform* transform = frame.FindTransform(kTrackerFromProbe);
    ASSERT_NE(transform, nullptr) << "INVALID, but present";
    // Inside the gap the nearest samples are more than 0.1 s away (0.58 and 1.2).
    const bool in_gap = frame.timestamp > 0.68 && frame.timestamp < 1.1;
    if (in_gap) {
      EXPECT_FALSE(transform->ok()) << frame.timestamp;
      ++invalid;
    } else if (frame.timestamp < 0.58 || frame.timestamp > 1.2) {
      EXPECT_TRUE(transform->ok()) << frame.timestamp;
    }
  }
  EXPECT_GE(invalid, 7);
  EXPECT_GE(component.stats().frames_without_pose, invalid);
}

// The tracker alone sets the pace (a pivot calibration): a frame, without an image, for
// every sample of the tool, at the sample's own time and pose; the video is ignored.
TEST(AcquisitionComponentTest, PosesOnlyRecordsAFrameForEverySampleOfTheTool) {
  AcquisitionOptions options;
  options.poses_only_tool = "ProbeToTracker";
  AcquisitionComponent component(
      options, {Play("video", VideoSequence(200, 20), 2, true),
                // 4 s of samples played at twice real time (the video lasts longer): long
                // enough that the recording starts before the tracker ends on a loaded machine.
                Play("tracker", TrackerSequence(0, 4, 50), 2, false)});
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  const RecordingOptions recording = Recording("acquisition_poses_only");
  component.RequestStartRecording(recording);
  ASSERT_EQ(component.WaitForState({S::kStopping}, 10), S::kStopping) << "the tracker ends";
  ASSERT_EQ(component.WaitForState({S::kSourceEnded}, 10), S::kSourceEnded);
  const TrackedSequence written = ReadSequenceMetafile(recording.path);
  EXPECT_EQ(written.width, 0);
  EXPECT_EQ(written.height, 0);
  ASSERT_GE(written.frames.size(), 100u) << "201 samples, less those before the recording started";
  for (size_t i = 0; i < written.frames.size(); ++i) {
    const TrackedFrame& frame = written.frames[i];
    EXPECT_TRUE(frame.image.empty());
    // Each frame is one sample: on the 50 Hz grid, one step after the one before it.
    EXPECT_NEAR(frame.timestamp * 50, std::round(frame.timestamp * 50), 1e-6);
    if (i > 0) {
      EXPECT_NEAR(frame.timestamp - written.frames[i - 1].timestamp, 0.02, 1e-6);
    }
    ASSERT_TRUE(frame.Pose(kTrackerFromProbe)) << frame.timestamp;
    EXPECT_MATRIX_NEAR(*frame.Pose(kTrackerFromProbe), TrueProbePose(frame.timestamp), 1e-9);
  }
  EXPECT_EQ(component.stats().frames_received, 201) << "every sample, no video frame";
}

TEST(AcquisitionComponentTest, ThePosesOnlyToolMustBeARequiredTool) {
  AcquisitionOptions options;
  options.poses_only_tool = "StylusToTracker";  // required_tools: ProbeToTracker
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("not one of required_tools"), std::string::npos) << why;
  options.required_tools = {"StylusToTracker"};
  EXPECT_TRUE(options.IsValid(&why)) << why;
}

TEST(AcquisitionComponentTest, CapturesOneFramePerTriggerAndRejectsTriggersWhenLive) {
  Seen seen;
  auto trigger = std::make_shared<ManualTrigger>("space bar");
  AcquisitionComponent component(AcquisitionOptions{}, VideoTrackerAndTrigger(10, 1, trigger),
                                 seen.Observer());
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  ASSERT_TRUE(trigger->Fire());
  ASSERT_TRUE(Eventually([&] { return seen.Rejected(I::kRequestCapture); })) << "not capturing yet";

  const RecordingOptions recording = Recording("acquisition_capture", 3);
  component.RequestStartCapturing(recording);
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kCapturing; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(component.stats().frames_recorded, 0) << "nothing without a trigger";
  for (int press = 1; press <= 3; ++press) {
    ASSERT_TRUE(trigger->Fire());
    ASSERT_TRUE(Eventually([&] { return component.stats().frames_recorded == press; }, 5)) << press;
  }
  ASSERT_EQ(component.WaitForState({S::kConnected}, 10), S::kConnected) << "3 frames: done";
  EXPECT_EQ(component.stats().triggers, 4);
  const TrackedSequence written = ReadSequenceMetafile(recording.path);
  ASSERT_EQ(written.frames.size(), 3u);
  EXPECT_LT(*written.frames[0].frame_number, *written.frames[1].frame_number);
}

TEST(AcquisitionComponentTest, InvalidRequestsAreRejectedAndReported) {
  Seen seen;
  AcquisitionComponent component(
      AcquisitionOptions{},
      {Play("video", VideoSequence(200, 20), 1, true), Play("tracker", TrackerSequence(0, 10.1, 20), 1, false)},
      seen.Observer());
  component.RequestStartRecording(Recording("acquisition_invalid"));
  ASSERT_TRUE(Eventually([&] { return seen.Rejected(I::kRequestStartRecording); }));
  EXPECT_EQ(component.state(), S::kIdle);
  EXPECT_FALSE(component.Accepts(I::kRequestStartRecording));
  EXPECT_TRUE(component.Accepts(I::kRequestConnect));

  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnected}, 10), S::kConnected);
  RecordingOptions wrong = Recording("acquisition_invalid");
  wrong.path += ".txt";
  component.RequestStartRecording(wrong);
  ASSERT_TRUE(Eventually([&] { return seen.SaidSomethingWith("recordings are written as .igs.mha"); }));
  EXPECT_EQ(component.state(), S::kConnected);

  component.RequestStartRecording(Recording("acquisition_invalid"));
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kRecording; }));
  component.RequestDisconnect();
  ASSERT_TRUE(Eventually([&] { return seen.Rejected(I::kRequestDisconnect); })) << "stop first";
  EXPECT_EQ(component.state(), S::kRecording);
  component.RequestStop();
  ASSERT_EQ(component.WaitForState({S::kConnected}, 10), S::kConnected);
  component.RequestDisconnect();
  ASSERT_EQ(component.WaitForState({S::kIdle}, 10), S::kIdle);
}

TEST(AcquisitionComponentTest, TheEndOfTheSourceIsAStateThatRefusesEveryRecordingRequest) {
  Seen seen;
  auto trigger = std::make_shared<ManualTrigger>("space bar");
  AcquisitionComponent component(AcquisitionOptions{}, VideoTrackerAndTrigger(1, 4, trigger),
                                 seen.Observer());
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kSourceEnded}, 10), S::kSourceEnded);
  EXPECT_TRUE(seen.SaidSomethingWith("the source has ended: every frame of it was delivered"));
  EXPECT_EQ(component.stats().frames_received, 20);
  EXPECT_EQ(component.stats().state, S::kSourceEnded);
  EXPECT_TRUE(component.Accepts(I::kRequestConnect));
  EXPECT_TRUE(component.Accepts(I::kRequestDisconnect));
  // Every request that would record is refused, in words, and the state stays.
  component.RequestStartRecording(Recording("acquisition_source_ended"));
  component.RequestStartCapturing(Recording("acquisition_source_ended"));
  component.RequestStop();
  EXPECT_TRUE(trigger->Fire());  // the trigger device still runs; the component refuses it
  for (I request : {I::kRequestStartRecording, I::kRequestStartCapturing, I::kRequestStop,
                    I::kRequestCapture}) {
    EXPECT_FALSE(component.Accepts(request)) << AcquisitionInputName(request);
    EXPECT_TRUE(Eventually([&] { return seen.Rejected(request); }))
        << AcquisitionInputName(request);
    EXPECT_TRUE(seen.SaidSomethingWith(std::string("rejected ") + AcquisitionInputName(request) +
                                       ": not valid while SourceEnded (the source has ended"))
        << AcquisitionInputName(request);
  }
  EXPECT_EQ(component.state(), S::kSourceEnded);
  EXPECT_FALSE(std::filesystem::exists(Recording("acquisition_source_ended").path));
  // Connecting again plays the source over; disconnecting goes back to Idle.
  component.RequestConnect();
  ASSERT_TRUE(Eventually([&] { return component.stats().frames_received == 40; }));
  ASSERT_EQ(component.WaitForState({S::kSourceEnded}, 10), S::kSourceEnded);
  component.RequestDisconnect();
  ASSERT_EQ(component.WaitForState({S::kIdle}, 10), S::kIdle);
}

TEST(AcquisitionComponentTest, AFailedConnectionIsAStateThatCanBeRetried) {
  int port = 0;
  {
    testing::IgtlTestServer closed;
    port = closed.port();
  }
  IgtlClientOptions igtl;
  igtl.port = port;
  igtl.connect_timeout_s = 0.2;
  Seen seen;
  AcquisitionComponent component(AcquisitionOptions{}, {std::make_shared<IgtlClient>(igtl)}, seen.Observer());
  component.RequestConnect();
  ASSERT_EQ(component.WaitForState({S::kConnectionFailed}, 10), S::kConnectionFailed);
  EXPECT_TRUE(seen.SaidSomethingWith("cannot connect to 127.0.0.1:" + std::to_string(port)));
  component.RequestConnect();  // retry: fails again, the same way
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kConnecting; }, 2) ||
              component.state() == S::kConnectionFailed);
  ASSERT_EQ(component.WaitForState({S::kConnectionFailed}, 10), S::kConnectionFailed);
  component.RequestDisconnect();
  ASSERT_EQ(component.WaitForState({S::kIdle}, 10), S::kIdle);
}

TEST(AcquisitionComponentTest, ADeviceLostMidRecordingLeavesAFileWithEveryFrameReceived) {
  testing::IgtlTestServer server;
  IgtlClientOptions igtl;
  igtl.port = server.port();
  igtl.reconnect_timeout_s = 0.3;
  igtl.retry_interval_s = 0.05;
  Seen seen;
  AcquisitionComponent component(AcquisitionOptions{}, {std::make_shared<IgtlClient>(igtl)}, seen.Observer());
  component.RequestConnect();
  ASSERT_TRUE(server.Accept(5));
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  const RecordingOptions recording = Recording("acquisition_lost", 100);
  component.RequestStartRecording(recording);
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kRecording; }));
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(server.Send(testing::PackTransform("ProbeToTracker", testing::PatternPose(i), 1 + 0.1 * i)));
    ASSERT_TRUE(server.Send(testing::PackImage("Image", testing::PatternImage(16, 12, i), 1 + 0.1 * i)));
  }
  ASSERT_TRUE(Eventually([&] { return component.stats().frames_recorded == 7; }));
  server.CloseClient();
  server.CloseListener();
  ASSERT_EQ(component.WaitForState({S::kConnectionFailed}, 10), S::kConnectionFailed);
  EXPECT_TRUE(seen.SaidSomethingWith("holds 7 frames"));
  const TrackedSequence written = ReadSequenceMetafile(recording.path);
  ASSERT_EQ(written.frames.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_MATRIX_NEAR(*written.frames[i].Pose(kTrackerFromProbe), testing::PatternPose(i), 1e-4);
  }
}

TEST(AcquisitionComponentTest, AFullQueueDropsFramesAndCountsThem) {
  AcquisitionOptions options;
  options.max_queued_frames = 1;
  Seen seen;
  // The component's thread is held up on its first message (the device's "connected"), so
  // the source's frames pile up behind a queue of one whatever the machine's load.
  AcquisitionObserver observer = seen.Observer();
  std::atomic<bool> held{false};
  observer.on_message = [&held](const std::string&) {
    if (!held.exchange(true)) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  };
  AcquisitionComponent component(options, {Play("video", VideoSequence(300, 20), 2000, true)}, observer);
  component.RequestConnect();
  ASSERT_TRUE(Eventually([&] {
    const AcquisitionStats s = component.stats();
    return s.frames_received + s.frames_dropped == 300;
  }));
  EXPECT_GT(component.stats().frames_dropped, 0);
}

TEST(AcquisitionComponentTest, ClosingMidRecordingKeepsTheFile) {
  const RecordingOptions recording = Recording("acquisition_closing");
  {
    AcquisitionComponent component(
        AcquisitionOptions{},
        {Play("video", VideoSequence(400, 20), 1, true), Play("tracker", TrackerSequence(0, 20.1, 20), 1, false)});
    component.RequestConnect();
    ASSERT_EQ(component.WaitForState({S::kConnected}, 10), S::kConnected);
    component.RequestStartRecording(recording);
    ASSERT_TRUE(Eventually([&] { return component.stats().frames_recorded >= 3; }));
  }
  EXPECT_GE(ReadSequenceMetafile(recording.path).frames.size(), 3u);
}

TEST(AcquisitionComponentTest, StatsNameTheFrames) {
  AcquisitionComponent component(
      AcquisitionOptions{},
      {Play("video", VideoSequence(100, 20), 1, true), Play("tracker", TrackerSequence(0, 5.1, 20), 1, false)});
  component.RequestConnect();
  ASSERT_TRUE(Eventually([&] { return component.stats().frames_received > 10; }));
  const AcquisitionStats stats = component.stats();
  EXPECT_NEAR(stats.video_rate_hz, 20, 2);
  EXPECT_NEAR(stats.tracker_rate_hz, 20, 2);
  EXPECT_EQ(stats.frames_dropped, 0);
  const std::string report = stats.FullReport();
  EXPECT_NE(report.find("tracker_from_probe"), std::string::npos) << report;
  EXPECT_NE(report.find("Connected"), std::string::npos) << report;
  EXPECT_THROW(AcquisitionComponent(AcquisitionOptions{},
                                    {Play("a", VideoSequence(1, 1), 1, true), Play("b", VideoSequence(1, 1), 1, true)}),
               std::invalid_argument);
}

TEST(AcquisitionComponentTest, TheRatesFallToZeroWhenTheSourceFallsSilent) {
  AcquisitionComponent component(AcquisitionOptions{},
                                 {Play("video", VideoSequence(20, 20), 1, true),
                                  Play("tracker", TrackerSequence(0, 1.0, 20), 1, false)});
  component.RequestConnect();
  ASSERT_TRUE(Eventually([&] { return component.stats().frames_received == 20; }));
  EXPECT_NEAR(component.stats().video_rate_hz, 20, 2);
  // Nothing more arrives: after the rate window the rate says so (not the last 20 frames/s).
  ASSERT_TRUE(Eventually([&] {
    const AcquisitionStats s = component.stats();
    return s.video_rate_hz == 0 && s.tracker_rate_hz == 0;
  }));
}

TEST(AcquisitionComponentTest, TheWallClockLimitStopsARecordingWhoseSourceSendsNothing) {
  testing::IgtlTestServer server;  // accepts, then stays silent
  IgtlClientOptions igtl;
  igtl.port = server.port();
  igtl.read_timeout_s = 60;
  Seen seen;
  AcquisitionComponent component(AcquisitionOptions{}, {std::make_shared<IgtlClient>(igtl)},
                                 seen.Observer());
  component.RequestConnect();
  ASSERT_TRUE(server.Accept(5));
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  RecordingOptions recording = Recording("acquisition_wall_limit", 100);
  recording.max_duration_s = 0.5;
  recording.max_wall_s = 0.8;
  const auto start = std::chrono::steady_clock::now();
  component.RequestStartRecording(recording);
  ASSERT_TRUE(Eventually([&] { return component.state() == S::kRecording; }));
  ASSERT_EQ(component.WaitForState({S::kConnected}, 5), S::kConnected);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  EXPECT_TRUE(seen.SaidSomethingWith("0.8 s since the start: stopping"));
  EXPECT_TRUE(seen.SaidSomethingWith("nothing recorded (no frame arrived)"));
}

TEST(AcquisitionComponentTest, SkippedMessagesAreCountedByReasonInTheStats) {
  testing::IgtlTestServer server;
  IgtlClientOptions igtl;
  igtl.port = server.port();
  AcquisitionComponent component(AcquisitionOptions{}, {std::make_shared<IgtlClient>(igtl)});
  component.RequestConnect();
  ASSERT_TRUE(server.Accept(5));
  ASSERT_EQ(component.WaitForState({S::kConnected, S::kConnectionFailed}, 10), S::kConnected);
  testing::Bytes corrupt = testing::PackImage("Image", testing::PatternImage(16, 12, 0), 1);
  corrupt[kIgtlHeaderSize + 100] ^= 1;  // its CRC fails
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(server.Send(corrupt));
  ASSERT_TRUE(server.Send(EncodeIgtlHello()));  // a STATUS: not used
  ASSERT_TRUE(server.Send(testing::PackImage("Image", testing::PatternImage(16, 12, 1), 2)));
  ASSERT_TRUE(Eventually([&] { return component.stats().frames_received == 1; }));
  const AcquisitionStats stats = component.stats();
  EXPECT_EQ(stats.skipped, (std::vector<std::pair<std::string, long long>>{
                               {"CRC failure", 3}, {"type STATUS not used", 1}}));
  EXPECT_NE(stats.BriefReport().find("4 messages skipped (3 CRC failure, 1 type STATUS not used)"),
            std::string::npos)
      << stats.BriefReport();
}

}  // namespace
}  // namespace uscal
