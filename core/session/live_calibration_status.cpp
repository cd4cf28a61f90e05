#include "core/session/live_calibration_status.h"

#include <nlohmann/json.hpp>

#include <cstdio>

#include "core/io/igstk_xml.h"
#include "core/util/json_number.h"

namespace uscal {

namespace {

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string CoverageText(const std::vector<MotionCoverageItem>& coverage) {
  std::string text;
  for (const MotionCoverageItem& item : coverage) {
    text += (text.empty() ? "" : ", ") + item.name + " " + Format("%.0f", item.measured) + "/" +
            Format("%.0f", item.needed) + " " + item.unit;
  }
  return text;
}

}  // namespace

std::string LiveCalibrationStatus::BriefReport() const {
  const std::string at =
      history.empty() ? "" : " at " + Format("%.1f", history.back().time_s) + " s";
  std::string text = "frames " + std::to_string(frames_received) + " (" +
                     std::to_string(frames_with_features) + " with " + features_word + ", " +
                     std::to_string(frames_queued) + " queued), solve " +
                     std::to_string(solves_done) + at + ": ";
  if (precision_mm) {
    text += "precision " + Format("%.2f", *precision_mm) + " mm, condition " +
            Format("%.0f", scaled_condition);
  } else {
    text += "not determined";
  }
  if (!coverage.empty()) text += "; " + CoverageText(coverage);
  if (good_enough) text += "; GOOD ENOUGH";
  return text + "; advice: " + advice;
}

std::string LiveCalibrationStatus::FullReport() const {
  std::string text = "live calibration: " + LiveStateName(state) + "\n";
  text += "frames received " + std::to_string(frames_received) + ", segmented " +
          std::to_string(frames_segmented) + ", with " + features_word + " " +
          std::to_string(frames_with_features) + ", queued " + std::to_string(frames_queued) +
          "\n";
  text += "solves " + std::to_string(solves_done) + " (" + std::to_string(solves_failed) +
          " not determined); latency " + Format("%.3f", latency_s) + " s, largest " +
          Format("%.3f", max_latency_s) + " s\n";
  for (const MotionCoverageItem& item : coverage) {
    text += "  " + item.name + ": " + Format("%.1f", item.measured) + " of " +
            Format("%.1f", item.needed) + " " + item.unit + (item.met() ? "" : "  (more needed)") +
            "\n";
  }
  if (!engine.empty()) text += "engine: " + engine + "\n";
  text += "scaled condition number " + Format("%.1f", scaled_condition) + " (limit " +
          Format("%.0f", max_condition) + ")\n";
  text += "predicted corner precision " +
          (precision_mm ? Format("%.3f", *precision_mm) + " mm" : std::string("not determined")) +
          " (target " + Format("%.2f", target_mm) + " mm)\n";
  text += std::string("good enough: ") + (good_enough ? "yes" : "no") + "\n";
  text += "advice: " + advice + "\n";
  if (calibration) text += "\n" + calibration->FullReport();
  return text;
}

std::string LiveCalibrationStatus::ToJson() const {
  nlohmann::json j = calibration ? nlohmann::json::parse(calibration->ToJson())
                                 : nlohmann::json::object();
  nlohmann::json live;
  live["state"] = LiveStateName(state);
  live["frames_received"] = frames_received;
  live["frames_segmented"] = frames_segmented;
  live["frames_with_" + features_word] = frames_with_features;
  live["engine"] = engine;
  live["frames_queued"] = frames_queued;
  live["solves"] = solves_done;
  live["solves_not_determined"] = solves_failed;
  live["scaled_condition"] = NumberOrInf(scaled_condition);
  live["precision_mm"] = precision_mm ? nlohmann::json(*precision_mm) : nlohmann::json();
  live["target_mm"] = target_mm;
  live["max_condition"] = max_condition;
  live["good_enough"] = good_enough;
  live["advice"] = advice;
  live["latency_s"] = latency_s;
  live["max_latency_s"] = max_latency_s;
  nlohmann::json items = nlohmann::json::array();
  for (const MotionCoverageItem& item : coverage) {
    items.push_back({{"motion", item.name}, {"unit", item.unit}, {"measured", item.measured},
                     {"needed", item.needed}, {"met", item.met()}});
  }
  live["coverage"] = items;
  nlohmann::json history_json = nlohmann::json::array();
  for (const PrecisionSample& s : history) {
    history_json.push_back({{"frames", s.frames}, {"frames_used", s.frames_used},
                            {"time_s", s.time_s}, {"determined", s.determined},
                            {"precision_mm", s.precision_mm},
                            {"condition", NumberOrInf(s.condition)}, {"advice", s.advice}});
  }
  live["history"] = history_json;
  j["live"] = live;
  return j.dump(2) + "\n";
}

std::string LiveCalibrationXml(const CalibrationReport& report, Phantom phantom,
                               const std::string& path) {
  return CalibrationXmlText(report.probe_from_image, report.rms_mm,
                            std::string("US calibration - ") + PhantomName(phantom) +
                                " phantom (uscal, live)",
                            path);
}

}  // namespace uscal
