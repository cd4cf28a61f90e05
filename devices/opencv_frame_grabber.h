#pragma once
// A frame grabber through OpenCV's VideoCapture (Prager 1998 and 002 digitised the scanner's
// video output with a frame grabber): a UVC/V4L2 capture device by index, or a video file or
// stream URL. Frames are cropped to the ultrasound image, converted to 8-bit grey and
// timestamped.
#include <string>

#include "devices/device.h"
#include "devices/device_thread.h"

namespace uscal {

struct FrameGrabberOptions {
  // "0", "1", ...: a capture device index (/dev/videoN); anything else: a file or URL.
  std::string source = "0";
  // The ultrasound image inside the grabbed frame; width = height = 0 keeps the full frame.
  int crop_x = 0, crop_y = 0, crop_width = 0, crop_height = 0;
  // Files are delivered at their own frame rate and stamped on the device clock, as a live
  // device would be (false: as fast as they decode, stamped with their media time).
  bool pace_files = true;
  std::string orientation = "MF";  // of the cropped image, for the recorded file

  bool IsValid(std::string* why) const;
  bool is_device_index() const;
};

class OpenCvFrameGrabber : public VideoSource {
 public:
  // Throws std::invalid_argument when the options are not valid.
  explicit OpenCvFrameGrabber(FrameGrabberOptions options);
  ~OpenCvFrameGrabber() override;

  std::string name() const override;
  std::string ImageOrientation() const override { return options_.orientation; }
  void Start(DeviceSink* sink) override;
  void Stop() override;

 private:
  void Grab(DeviceSink* sink, const DeviceThread& thread);

  FrameGrabberOptions options_;
  DeviceThread thread_;  // last member: joined first
};

}  // namespace uscal
