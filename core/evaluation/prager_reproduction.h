#pragma once
// The simulated reproduction of Prager 1998's comparison (Prager et al. 1998, "Comparison of
// calibration techniques"): repeated calibrations with the cross-wire, three-wire,
// single-wall and Cambridge phantoms under Table 2's protocols (the simulator's `paper`
// protocol), each followed by the reconstruction-precision scan of Fig. 9 (49 views of a
// cross) and the accuracy scan of Fig. 10-11 (8 views of each of 8 pins 100 mm apart), and
// Tables 3-6 computed from them with the measures of this folder. The paper's own figures
// are kept beside ours.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/calibration/calibration_report.h"
#include "core/evaluation/evaluation_tables.h"
#include "core/evaluation/localised_features.h"
#include "core/evaluation/sample_statistics.h"
#include "core/simulation/simulation_options.h"
#include "core/util/job_control.h"

namespace uscal {

struct PragerReproductionOptions {
  // Trials of the cross-wire, single-wall and Cambridge phantoms; the three-wire phantom gets
  // half as many (the paper: 20 and 10).
  int trials = 20;
  uint64_t seed = 1;
  LocalisationNoise localisation;  // clicked points and detected lines
  // The three-wire phantom as built: each end of each wire off its drawing by a Gaussian of
  // this many mm per axis (the paper blames the three-wire's poor figures on the wires not
  // being "in reality, mutually orthogonal"). One phantom, built once, for all trials; the
  // calibration assumes the drawing.
  double wire_construction_sigma_mm = 0.5;
  // Single-wall and Cambridge lines from Prager's detector (core/segmentation) on rendered
  // B-scans instead of the true line plus noise: the simulator's own beam-thickness physics,
  // about 4 minutes instead of 1 second.
  bool detect_lines = false;
  int precision_views = 49;        // Fig. 9
  int accuracy_views_per_pin = 8;  // Fig. 10-11

  bool IsValid(std::string* why) const;
};

// The paper's figures for one phantom (Tables 3-6), to print beside ours.
struct PaperFigures {
  int trials;
  double scans_used, scans_total, rms_mm;                       // Table 3
  int t4_count; double t4_mean, t4_max;                         // Table 4
  int t5_count; double t5_mean, t5_max;                         // Table 5
  int t6_count; double t6_mean, t6_std, t6_min, t6_max;         // Table 6
};

struct PhantomReproduction {
  Phantom phantom = Phantom::kCrossWire;
  std::string name;  // "Cross-wire", ...
  PaperFigures paper{};
  int trials = 0;              // attempted
  int calibrated = 0;          // trials whose calibration succeeded
  std::vector<std::string> failures;  // one line per failed trial
  double scans_used = 0;       // mean over calibrated trials (Table 3)
  double scans_total = 0;
  double rms_mm = 0;           // mean RMS residual (Table 3)
  double scaled_condition_mean = 0;
  double scaled_condition_max = 0;
  SampleSummary calibration_precision;     // Table 4: |Delta R x| over pairs of trials
  SampleSummary reconstruction_precision;  // Table 5: |Delta T x| pooled over trials
  SampleSummary reconstruction_accuracy;   // Table 6: distance errors pooled over trials
  double corner_error_mean_mm = 0;         // the corner's distance from the truth (we know it)
  double rms_location_uncertainty_mm = 0;  // Detmer 1994's figure of the Fig. 9 clouds, mean
};

struct PragerReproductionReport {
  PragerReproductionOptions options;
  std::vector<PhantomReproduction> phantoms;  // cross-wire, three-wire, single-wall, Cambridge
  double seconds = 0;                         // wall time of the run
  // The first calibrated Cambridge trial and its evaluation (the Fig. 9 and Fig. 10-11
  // scans, the residual map, and Table 4 and Yaniv 2011's difference over all Cambridge
  // trials): what a clinic's printed report of one calibration looks like.
  std::optional<CalibrationReport> sample_report;
  EvaluationTables sample_tables;

  // Tables 3-6 in the paper's layout, "paper / ours" in each cell.
  std::string TablesText() const;
  // The same as Markdown tables, with the noise model and the discussion (docs/).
  std::string Markdown() const;
  nlohmann::json ToJson() const;
};

// The Markdown document with its generated block (between the two marker lines) replaced
// by `block`, the hand-written rest kept; a new document when there are no markers.
std::string ReplaceGeneratedBlock(const std::string& document, const std::string& block);

// Deterministic for the options. Returns what was done so far when cancelled.
PragerReproductionReport ReproducePrager1998(const PragerReproductionOptions& options,
                                             const JobControl* control = nullptr);

}  // namespace uscal
