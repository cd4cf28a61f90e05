// uscal reproduce prager1998 [--trials N] [--seed S]: the comparison of four
// phantoms re-run on the simulator (core/evaluation/prager_reproduction.h).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "app/cli/progress_line.h"
#include "app/cli/standard_output.h"
#include "core/evaluation/html_report.h"
#include "core/evaluation/prager_reproduction.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal::cli {
namespace {

struct ReproduceArguments {
  PragerReproductionOptions options;
  std::string markdown = "docs/reproduction-prager1998.md";
  std::string json;
  std::string html;  // the sample report of one Cambridge calibration
};

void CheckWritable(const std::string& path, const char* flag) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw InputError(std::string(flag) + " " + path + ": folder " + parent.string() +
                     " does not exist (run from the repository root or pass " + flag + ")");
  }
}

int RunReproduction(const ReproduceArguments& args) {
  std::string why;
  if (!args.options.IsValid(&why)) throw InputError("uscal reproduce prager1998: " + why);
  CheckWritable(args.markdown, "--out");
  if (!args.json.empty()) CheckWritable(args.json, "--json");
  if (!args.html.empty()) CheckWritable(args.html, "--html");
  ProgressLine progress("calibrations");
  const JobControl control(progress.Callback());
  const PragerReproductionReport report = ReproducePrager1998(args.options, &control);
  progress.Finish();
  std::FILE* summary = SummaryStream(args.markdown);
  std::fprintf(summary, "%s", report.TablesText().c_str());
  std::fprintf(summary, "elapsed_s: %.1f s\n", report.seconds);
  // Standard output gets the generated block alone; a file keeps the text around it.
  std::string existing;
  if (!IsStandardOutput(args.markdown) && std::filesystem::exists(args.markdown)) {
    existing = ReadTextFile(args.markdown, InputKind::kText);
    ForgetInput(args.markdown);  // updated in place: its generated block is replaced
  }
  WriteFileAtomically(args.markdown, ReplaceGeneratedBlock(existing, report.Markdown()));
  std::fprintf(summary, "wrote %s\n", args.markdown.c_str());
  if (!args.json.empty()) {
    WriteFileAtomically(args.json, report.ToJson().dump(2) + "\n");
    std::fprintf(summary, "wrote %s\n", args.json.c_str());
  }
  if (!args.html.empty()) {
    if (!report.sample_report) throw UnidentifiableError("--html: no Cambridge trial calibrated");
    HtmlReportOptions html;
    html.title = "Ultrasound probe calibration report";
    html.command_line = "uscal reproduce prager1998 --trials " + std::to_string(args.options.trials) +
                        " --seed " + std::to_string(args.options.seed) + " --html " + args.html +
                        " (sample: simulated Cambridge phantom, trial 1)";
    WriteFileAtomically(args.html, RenderCalibrationReportHtml(*report.sample_report,
                                                               &report.sample_tables, html));
    const std::string json_path = args.html.substr(0, args.html.rfind('.')) + ".json";
    nlohmann::json j;
    j["calibration"] = nlohmann::json::parse(report.sample_report->ToJson());
    j["evaluation"] = report.sample_tables.ToJson();
    WriteFileAtomically(json_path, j.dump(2) + "\n");
    std::fprintf(summary, "wrote %s and %s\n", args.html.c_str(), json_path.c_str());
  }
  return kExitOk;
}

}  // namespace

void AddReproduceCommand(CLI::App& app, int* exit_code) {
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "re-run a paper's experiments on the simulator");
  reproduce->require_subcommand(1);
  CLI::App* prager = reproduce->add_subcommand(
      "prager1998",
      "Prager et al. 1998: Tables 3-6 for the cross-wire, three-wire, single-wall "
      "and Cambridge phantoms, ours beside the paper's");
  auto args = std::make_shared<ReproduceArguments>();
  prager->add_option("--trials", args->options.trials,
                     "calibrations per phantom (three-wire: half as many)")
      ->capture_default_str();
  prager->add_option("--seed", args->options.seed, "seed of every random choice")
      ->capture_default_str();
  prager->add_option("--point-noise", args->options.localisation.point_sigma_px,
                     "clicked point localisation noise, pixels per axis")
      ->capture_default_str();
  prager->add_option("--line-noise", args->options.localisation.line_sigma_px,
                     "detected line end noise in depth, pixels")
      ->capture_default_str();
  prager->add_option("--out", args->markdown,
                     "Markdown file whose generated block receives the tables (-: the block "
                     "alone, to stdout)")
      ->capture_default_str();
  prager->add_option("--json", args->json, "also write the figures as JSON");
  prager->add_option("--html", args->html,
                     "also write the printable report of the first Cambridge calibration with "
                     "its evaluation (a sample; JSON beside it)");
  prager->add_flag("--detect-lines", args->options.detect_lines,
                   "single-wall and Cambridge lines from the line detector on rendered B-scans "
                   "(minutes) instead of the true lines plus noise (a second)");
  prager->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunReproduction(*args); });
  });
}

}  // namespace uscal::cli
