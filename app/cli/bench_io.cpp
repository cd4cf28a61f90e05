// uscal bench io [FILE] (cli.md): load_s, the time ReadSequenceMetafile takes for the 201-frame
// compressed water-tank recording (or FILE), and inflate_s, a bare zlib inflate of the same
// compressed bytes already in memory into a fresh block of the same size, in the same run. The
// loader inflates straight into its one pixel block, so load_over_inflate should be close to 1.
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/bench.h"
#include "app/cli/exit_codes.h"
#include "core/io/sequence_metafile.h"
#include "core/util/errors.h"
#include "core/util/input_file.h"

namespace uscal::cli {
namespace {

struct BenchIoArguments {
  std::string file;
  int repeats = 3;
};

double Seconds(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The compressed pixel block of `info`'s file, read into memory.
std::string CompressedBytes(const SequenceFileInfo& info) {
  const std::string data = ReadInputFile(info.data_path);
  if (info.data_offset + info.compressed_data_size > static_cast<std::int64_t>(data.size())) {
    throw InputError(info.path + ": compressed data runs past the end of the file");
  }
  return data.substr(static_cast<size_t>(info.data_offset), static_cast<size_t>(info.compressed_data_size));
}

// One zlib inflate of `compressed` into a fresh block of `size` bytes, as the loader does.
double InflateSeconds(const std::string& compressed, size_t size) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<std::uint8_t[]> block(new std::uint8_t[size]);
  z_stream zlib{};
  inflateInit(&zlib);
  zlib.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  zlib.avail_in = static_cast<uInt>(compressed.size());
  zlib.next_out = block.get();
  zlib.avail_out = static_cast<uInt>(size);
  const int status = inflate(&zlib, Z_FINISH);
  inflateEnd(&zlib);
  const double seconds = Seconds(start);
  if (status != Z_STREAM_END || zlib.total_out != size) throw InputError("bench io: inflate failed");
  return seconds;
}

}  // namespace

void AddBenchIo(CLI::App& bench, int* exit_code) {
  auto args = std::make_shared<BenchIoArguments>();
  CLI::App* io = bench.add_subcommand(
      "io", "load_s (read a compressed sequence) and inflate_s (bare zlib inflate of its bytes)");
  io->add_option("FILE,--file", args->file,
                 "compressed .igs.mha (default: shared/data/" + std::string(kWaterTank) + ")");
  io->add_option("--repeats", args->repeats, "runs of each; the best is printed")->capture_default_str();
  io->callback([args, exit_code] {
    *exit_code = RunReportingErrors([&] {
      const std::string path = args->file.empty() ? FindWaterTank() : args->file;
      if (path.empty()) {
        throw InputError(std::string("bench io: no FILE given and shared/data/") + kWaterTank + " not found");
      }
      if (args->repeats < 1) throw InputError("bench io: --repeats must be at least 1");
      const SequenceFileInfo info = SequenceMetafileReader(path).info();
      if (!info.compressed) throw InputError(path + ": not compressed: bench io compares with an inflate");
      const size_t pixel_bytes = static_cast<size_t>(info.width) * info.height * info.frames;
      const std::string compressed = CompressedBytes(info);
      double load = 1e300, inflate = 1e300;
      for (int run = 0; run < args->repeats; ++run) {
        const auto start = std::chrono::steady_clock::now();
        const TrackedSequence sequence = ReadSequenceMetafile(path);
        load = std::min(load, Seconds(start));
        inflate = std::min(inflate, InflateSeconds(compressed, pixel_bytes));
      }
      PrintFigure("frames", info.frames, "frames");
      PrintFigure("pixel_bytes", static_cast<double>(pixel_bytes), "B");
      PrintFigure("compressed_bytes", static_cast<double>(compressed.size()), "B");
      PrintFigure("load_s", load, "s");
      PrintFigure("inflate_s", inflate, "s");
      PrintFigure("load_over_inflate", load / inflate, "x");
      PrintFigure("load_mb_per_s", pixel_bytes / load / 1e6, "MB/s");
      return kExitOk;
    });
  });
}

}  // namespace uscal::cli
