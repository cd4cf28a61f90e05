// uscal serve-calibration --igtl-server PORT CAL.xml (cli.md; devices/igtl_transform_server.h):
// publishes the calibration's ImageToProbe as an OpenIGTLink TRANSFORM, so 3D Slicer
// (OpenIGTLinkIF, connected as a client) shows the image where it belongs, live. The file is
// watched: each time it changes (a new calibration written over it) the new matrix goes to
// every client; each client also gets it on connecting.
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "app/cli/commands.h"
#include "app/cli/exit_codes.h"
#include "core/io/calibration_file.h"
#include "core/util/errors.h"
#include "devices/igtl_transform_server.h"

namespace uscal::cli {
namespace {

struct ServeArguments {
  std::string calibration;
  IgtlServerOptions server;
  double duration = 0;  // 0: until Ctrl-C
};

std::atomic<bool> g_interrupted{false};
void OnInterrupt(int) { g_interrupted.store(true); }

// What identifies a version of the file: a rewrite (atomic rename) changes the inode too.
struct FileVersion {
  long long mtime_ns = -1, size = -1, inode = -1;
  bool operator==(const FileVersion& o) const {
    return mtime_ns == o.mtime_ns && size == o.size && inode == o.inode;
  }
};

FileVersion VersionOf(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return {};
  return {static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec,
          static_cast<long long>(info.st_size), static_cast<long long>(info.st_ino)};
}

Eigen::Matrix4d ImageToProbe(const std::string& path) {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  matrix.topRows<3>() = ReadCalibrationFile(path).probe_from_image;
  return matrix;
}

int RunServe(const ServeArguments& args) {
  std::string why;
  if (!args.server.IsValid(&why)) throw InputError("--igtl-server: " + why);
  if (!(args.duration >= 0)) throw InputError("--duration: must be >= 0 s");
  FileVersion version = VersionOf(args.calibration);
  Eigen::Matrix4d matrix = ImageToProbe(args.calibration);  // a bad file: exit 2 before listening
  IgtlTransformServer server(args.server, [](const std::string& line) {
    std::fprintf(stderr, "serve-calibration: %s\n", line.c_str());
  });
  server.SetTransform(matrix);
  if (args.server.bind_address != "127.0.0.1" && args.server.bind_address != "localhost" &&
      args.server.bind_address != "::1") {
    std::fprintf(stderr,
                 "serve-calibration: listening beyond this machine (%s): any host that "
                 "reaches it can connect\n",
                 args.server.bind_address.c_str());
  }
  // The address first, on a line of its own, for scripts (with port 0 it is the one chosen).
  std::printf("listening on %s, sending %s from %s\n", server.address().c_str(),
              server.device().c_str(), args.calibration.c_str());
  std::fflush(stdout);
  g_interrupted.store(false);
  const auto previous_handler = std::signal(SIGINT, OnInterrupt);
  const auto start = std::chrono::steady_clock::now();
  int updates = 0;
  while (!g_interrupted.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (args.duration > 0 && elapsed >= args.duration) break;
    const FileVersion now = VersionOf(args.calibration);
    if (now == version) continue;
    version = now;
    try {
      matrix = ImageToProbe(args.calibration);
    } catch (const InputError& e) {
      std::fprintf(stderr,
                   "serve-calibration: %s changed but cannot be read (%s); still sending "
                   "the previous calibration\n",
                   args.calibration.c_str(), e.what());
      continue;
    }
    server.SetTransform(matrix);
    ++updates;
    std::fprintf(stderr, "serve-calibration: %s changed: sending the new %s to %d client%s\n",
                 args.calibration.c_str(), server.device().c_str(), server.client_count(),
                 server.client_count() == 1 ? "" : "s");
  }
  std::signal(SIGINT, previous_handler);
  std::printf("sent %lld %s messages (%d calibration update%s); %d client%s connected at the end\n",
              server.messages_sent(), server.device().c_str(), updates, updates == 1 ? "" : "s",
              server.client_count(), server.client_count() == 1 ? "" : "s");
  return kExitOk;
}

}  // namespace

void AddServeCalibrationCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ServeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "serve-calibration",
      "send a calibration's ImageToProbe to OpenIGTLink clients (3D Slicer), again on each change");
  cmd->add_option("CAL", args->calibration, "calibration file: IGSTK or PLUS XML, or ITK .tfm")
      ->required();
  cmd->add_option("--igtl-server", args->server.port,
                  "TCP port to listen on (18944 is OpenIGTLink's; 0: any free port)")
      ->required();
  cmd->add_option("--bind", args->server.bind_address,
                  "address to listen on (0.0.0.0: every interface)")
      ->capture_default_str();
  cmd->add_option("--device", args->server.device, "the TRANSFORM's device name")
      ->capture_default_str();
  cmd->add_option("--duration", args->duration, "stop after S seconds (default: at Ctrl-C)");
  cmd->callback(
      [args, exit_code] { *exit_code = RunReportingErrors([&] { return RunServe(*args); }); });
}

}  // namespace uscal::cli
