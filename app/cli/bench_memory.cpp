// uscal bench memory: the peak memory (max RSS) of each command that reads a long recording,
// on a sequence generated for the purpose (5,000 frames of 820 x 616 by default: 2.5 GB of
// pixels, the size of a long PLUS recording). Each command runs as a child process of this
// one; its max RSS is the kernel's (wait4), so nothing the parent allocated counts.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/evaluation/localised_features.h"
#include "core/geometry/frames.h"
#include "core/io/igstk_xml.h"
#include "core/io/points_csv.h"
#include "core/io/sequence_metafile.h"
#include "core/simulation/simulator.h"
#include "core/simulation/truth_json.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

struct MemoryBenchArguments {
  int frames = 5000;
  int width = 820;
  int height = 616;
  int large_points_rows = 1'200'000;  // ~300 MB of points CSV, for info
  std::string dir;                    // empty: a temporary folder, removed at the end
};

// The recording: a single-wall scan (images; lines for calibrate and temporal-calibrate) with
// a stylus pivoting in each frame (StylusToTracker, for pivot --sequence), uncompressed so
// that the commands' own cost shows, not zlib's. Plus a cross-wire points CSV of as many
// frames and its true calibration (for calibrate --points and evaluate), and a points CSV of
// its rows repeated past the 256 MB cap (for info, which streams it).
void GenerateInputs(const MemoryBenchArguments& args, const std::string& dir) {
  SimulationOptions wall;
  wall.phantom = Phantom::kSingleWall;
  wall.frames = args.frames;
  wall.width = args.width;
  wall.height = args.height;
  wall.latency_s = 0.05;
  SimulationOptions pivot = wall;
  pivot.phantom = Phantom::kPivot;
  pivot.render_images = false;
  const SimulatedScan stylus = Simulate(pivot);
  SimulatedScan scan = Simulate(wall);
  for (size_t i = 0; i < scan.sequence.frames.size() && i < stylus.sequence.frames.size(); ++i) {
    if (const auto pose = stylus.sequence.frames[i].Pose(kTrackerFromStylus)) {
      scan.sequence.frames[i].SetTransform(kTrackerFromStylus, *pose, TransformStatus::kOk);
    }
  }
  SequenceWriteOptions write;
  write.compress = false;
  WriteSimulatedScan(&scan, dir + "/seq.igs.mha", write);

  SimulationOptions cross = wall;
  cross.phantom = Phantom::kCrossWire;
  cross.render_images = false;
  const SimulatedScan points_scan = Simulate(cross);
  std::mt19937_64 rng(1);
  const TrackedPoints points = ClickedPoints(points_scan, LocalisationNoise(), rng);
  WritePointsCsv(points, dir + "/points.csv");
  // The same rows again and again, past the CSV size cap: info must stream it.
  TrackedPoints many;
  many.reserve(static_cast<size_t>(args.large_points_rows));
  while (!points.empty() && static_cast<int>(many.size()) < args.large_points_rows) {
    many.push_back(points[many.size() % points.size()]);
  }
  WritePointsCsv(many, dir + "/many_points.csv");
  WriteCalibrationXml(points_scan.truth.probe_from_image, 0, "true calibration", dir + "/true.xml");
}

struct ChildResult {
  int exit_code = -1;
  double max_rss_mb = 0;
  double seconds = 0;
};

// Runs this executable with `arguments`, output to `log`; its max RSS from wait4.
ChildResult RunChild(const std::vector<std::string>& arguments, const std::string& log) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> copies = arguments;
  for (std::string& argument : copies) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw InputError("bench memory: fork failed");
  if (pid == 0) {
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (out == nullptr || ::dup2(::fileno(stdout), STDERR_FILENO) < 0) ::_exit(127);
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (::wait4(pid, &status, 0, &usage) != pid) throw InputError("bench memory: wait4 failed");
  ChildResult result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.max_rss_mb = usage.ru_maxrss / 1024.0;  // kilobytes on Linux
  return result;
}

struct MeasuredCommand {
  std::string key;
  std::vector<std::string> arguments;
};

std::vector<MeasuredCommand> Commands(const MemoryBenchArguments& args, const std::string& dir) {
  const std::string seq = dir + "/seq.igs.mha";
  const std::string roi = "0,0," + std::to_string(args.width) + "," + std::to_string(args.height);
  return {
      {"info_sequence", {"info", seq}},
      {"detect_lines", {"detect-lines", seq, "--roi", roi, "--out", dir + "/lines.csv"}},
      {"calibrate_sequence",
       {"calibrate", "--phantom", "single-wall", "--sequence", seq, "--lines", dir + "/lines.csv",
        "--out", dir + "/plane.xml"}},
      {"pivot_sequence",
       {"pivot", "--sequence", seq, "--tool", "Stylus", "--out", dir + "/tip.json"}},
      // Its paper-protocol scan barely determines the lag (devices.md); the memory is what
      // is measured here, so the lag is taken whatever its contrast.
      {"temporal_calibrate", {"temporal-calibrate", seq, "--roi", roi, "--min-lag-contrast", "1"}},
      {"info_points", {"info", dir + "/points.csv"}},
      {"info_many_points", {"info", dir + "/many_points.csv"}},
      {"calibrate_points",
       {"calibrate", "--phantom", "cross-wire", "--points", dir + "/points.csv", "--out",
        dir + "/cross.xml"}},
      {"evaluate_reconstruction",
       {"evaluate", "reconstruction", "--calibration", dir + "/true.xml", "--points",
        dir + "/points.csv", "--html", dir + "/reconstruction.html"}},
  };
}

int RunMemoryBench(const MemoryBenchArguments& args) {
  if (args.frames < 100 || args.width < 64 || args.height < 64) {
    throw InputError("bench memory: at least 100 frames of 64 x 64");
  }
  const bool temporary = args.dir.empty();
  std::string dir = args.dir;
  if (temporary) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "uscal-bench-memory-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw InputError("bench memory: cannot make a temporary folder");
    dir = pattern;
  }
  std::filesystem::create_directories(dir);
  const auto start = std::chrono::steady_clock::now();
  GenerateInputs(args, dir);
  PrintFigure("frames", args.frames, "");
  PrintFigure("sequence_mb", std::filesystem::file_size(dir + "/seq.igs.mha") / 1e6, "MB");
  PrintFigure("many_points_csv_mb", std::filesystem::file_size(dir + "/many_points.csv") / 1e6,
              "MB");
  PrintFigure("generate_s",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), "s");
  int failed = 0;
  for (const MeasuredCommand& command : Commands(args, dir)) {
    const ChildResult result = RunChild(command.arguments, dir + "/" + command.key + ".log");
    PrintFigure(command.key + "_max_rss_mb", result.max_rss_mb, "MB");
    PrintFigure(command.key + "_s", result.seconds, "s");
    if (result.exit_code != 0) {
      PrintFigure(command.key + "_exit_code", result.exit_code,
                  "(see " + dir + "/" + command.key + ".log)");
      ++failed;
    }
  }
  if (temporary && failed == 0) std::filesystem::remove_all(dir);
  return kExitOk;
}

}  // namespace

void AddBenchMemory(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<MemoryBenchArguments>();
  CLI::App* cmd =
      bench.add_subcommand("memory", "max RSS of each command on a generated long recording");
  cmd->add_option("--frames", args->frames, "frames of the generated sequence")
      ->capture_default_str();
  cmd->add_option("--width", args->width, "image width")->capture_default_str();
  cmd->add_option("--height", args->height, "image height")->capture_default_str();
  cmd->add_option("--points-rows", args->large_points_rows, "rows of the large points CSV for info")
      ->capture_default_str();
  cmd->add_option("--dir", args->dir,
                  "folder for the generated files, kept (default: a temporary one, removed)");
  cmd->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] { return RunMemoryBench(*args); });
  });
}

}  // namespace uscal::cli
