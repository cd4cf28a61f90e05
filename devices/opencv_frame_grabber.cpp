#include "devices/opencv_frame_grabber.h"

#include <chrono>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "devices/device_clock.h"

namespace uscal {

bool FrameGrabberOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (source.empty()) return fail("the video source is empty (a device index, file or URL)");
  if (crop_x < 0 || crop_y < 0 || crop_width < 0 || crop_height < 0) {
    return fail("the crop rectangle must not be negative");
  }
  if ((crop_width == 0) != (crop_height == 0)) {
    return fail("the crop needs both a width and a height (or neither)");
  }
  if (orientation.empty()) return fail("the image orientation is empty");
  return true;
}

bool FrameGrabberOptions::is_device_index() const {
  return !source.empty() && source.size() <= 3 &&
         source.find_first_not_of("0123456789") == std::string::npos;
}

OpenCvFrameGrabber::OpenCvFrameGrabber(FrameGrabberOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("frame grabber: " + why);
}

OpenCvFrameGrabber::~OpenCvFrameGrabber() { Stop(); }

std::string OpenCvFrameGrabber::name() const {
  return options_.is_device_index() ? "video device " + options_.source
                                    : "video " + options_.source;
}

void OpenCvFrameGrabber::Start(DeviceSink* sink) {
  thread_.Start([this, sink](const DeviceThread& thread) { Grab(sink, thread); });
}

void OpenCvFrameGrabber::Stop() { thread_.Stop(); }

void OpenCvFrameGrabber::Grab(DeviceSink* sink, const DeviceThread& thread) {
  using Clock = std::chrono::steady_clock;
  const bool device = options_.is_device_index();
  // A local file that is not there: say so, rather than let every backend try it.
  const bool looks_local = options_.source.find("://") == std::string::npos;
  if (!device && looks_local && !std::filesystem::exists(options_.source)) {
    sink->OnDeviceStatus({name(), DeviceStatus::kFailed, "cannot open '" + options_.source + "': no such file"});
    return;
  }
  cv::VideoCapture capture;
  const bool opened = device ? capture.open(std::stoi(options_.source), cv::CAP_ANY)
                             : capture.open(options_.source, cv::CAP_ANY);
  if (!opened || !capture.isOpened()) {
    sink->OnDeviceStatus(
        {name(), DeviceStatus::kFailed,
         device ? "cannot open /dev/video" + options_.source +
                      " (no such device, or no permission: add the user to group 'video')"
                : "cannot open '" + options_.source + "' (missing file or unsupported codec)"});
    return;
  }
  const double file_fps = device ? 0 : capture.get(cv::CAP_PROP_FPS);
  sink->OnDeviceStatus({name(), DeviceStatus::kConnected, ""});
  const Clock::time_point start = Clock::now();
  const cv::Rect crop(options_.crop_x, options_.crop_y, options_.crop_width, options_.crop_height);
  cv::Mat grabbed, grey;
  long long number = 0;
  while (!thread.stop_requested()) {
    if (!capture.read(grabbed) || grabbed.empty()) {
      sink->OnDeviceStatus(device ? DeviceStatusEvent{name(), DeviceStatus::kFailed,
                                                      "the capture device stopped delivering"}
                                  : DeviceStatusEvent{name(), DeviceStatus::kEnded,
                                                      "end of file after " +
                                                          std::to_string(number) + " frames"});
      return;
    }
    // Frames are stamped on the device clock when they are delivered live (a capture device,
    // or a file paced at its frame rate), so they pair with other live devices (an
    // OpenIGTLink tracker stamped on arrival); an unpaced file keeps its media time.
    const double media_s = device        ? 0
                           : file_fps > 0 ? number / file_fps
                                          : capture.get(cv::CAP_PROP_POS_MSEC) / 1000;
    if (!device && options_.pace_files &&
        !thread.SleepUntil(start + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(media_s)))) {
      return;
    }
    const double timestamp = device || options_.pace_files ? DeviceClockSeconds() : media_s;
    if (grabbed.channels() == 1) {
      grey = grabbed;
    } else {
      cv::cvtColor(grabbed, grey, grabbed.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    }
    if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
    cv::Mat image = grey;
    if (crop.area() > 0) {
      if ((crop & cv::Rect(0, 0, grey.cols, grey.rows)) != crop) {
        sink->OnDeviceStatus({name(), DeviceStatus::kFailed,
                              "crop " + std::to_string(crop.x) + "," + std::to_string(crop.y) +
                                  "," + std::to_string(crop.width) + "," +
                                  std::to_string(crop.height) + " is outside the " +
                                  std::to_string(grey.cols) + " x " + std::to_string(grey.rows) +
                                  " frame"});
        return;
      }
      image = grey(crop);
    }
    GrayImage frame(image.cols, image.rows);
    cv::Mat pixels = frame.AsMat();  // a header over the frame's own pixels
    image.copyTo(pixels);
    sink->OnVideoFrame({frame, timestamp, number++, true});
  }
}

}  // namespace uscal
