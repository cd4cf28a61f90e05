// The conventions of the uscal program itself (docs/cli.md): --version, unknown subcommands
// named, `--out -`, --verbose, --help-all citing the papers, --phantom-def by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "core/io/calibration_file.h"
#include "core/util/atomic_file.h"
#include "tests/app/app_test_support.h"

namespace uscal::testing {
namespace {

CliRun Uscal(const std::string& dir, const std::string& arguments) {
  return RunShell(dir, UscalPath() + " " + arguments);
}

void ExpectOneLineError(const CliRun& run, const std::string& words) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  ASSERT_FALSE(run.err.empty());
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "not one line: " << run.err;
  EXPECT_NE(run.err.find(words), std::string::npos) << run.err;
}

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

TEST(UscalProgramTest, VersionIsTheProjectVersionAndTheGitDescription) {
  const std::string dir = TempDir("UscalVersion");
  const CliRun run = Uscal(dir, "--version");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string line = FirstLine(run.out);
  EXPECT_EQ(line.rfind(std::string("uscal ") + USCAL_PROJECT_VERSION, 0), 0u) << line;
  if (std::filesystem::exists(std::string(USCAL_SOURCE_DIR) + "/.git")) {
    EXPECT_TRUE(std::regex_search(line, std::regex(R"( \(git [0-9a-z.\-]+\)$)"))) << line;
  }
  // A build tree finds its resources in the source tree.
  EXPECT_NE(run.out.find(std::string("\nresources: ") + USCAL_SOURCE_DIR + "/resources\n"),
            std::string::npos)
      << run.out;
  // Also after a subcommand's name, as CLI11 treats it.
  EXPECT_EQ(FirstLine(Uscal(dir, "info --version").out), line);
}

TEST(UscalProgramTest, StudioVersionNeedsNoDisplay) {
  if (!std::filesystem::exists(StudioPath())) GTEST_SKIP() << "uscal-studio is not built";
  const std::string dir = TempDir("StudioVersion");
  const CliRun studio =
      RunShell(dir, "env -u DISPLAY -u WAYLAND_DISPLAY " + StudioPath() + " --version");
  ASSERT_EQ(studio.exit_code, 0) << studio.err;
  const std::string cli = FirstLine(Uscal(dir, "--version").out);
  EXPECT_EQ(FirstLine(studio.out), "uscal-studio" + cli.substr(std::string("uscal").size()));
}

TEST(UscalProgramTest, UnknownSubcommandsAreNamed) {
  const std::string dir = TempDir("UscalUnknownSubcommand");
  ExpectOneLineError(Uscal(dir, "calibrat --phantom cambridge"),
                     "unknown subcommand 'calibrat' of uscal (one of info, simulate, detect-lines, "
                     "segment-wires, calibrate,");
  ExpectOneLineError(Uscal(dir, "evaluate precison a.xml b.xml"),
                     "unknown subcommand 'precison' of uscal evaluate (one of precision, "
                     "reconstruction, accuracy, validate)");
  ExpectOneLineError(Uscal(dir, "reproduce"), "give a subcommand of uscal reproduce: prager1998");
  ExpectOneLineError(Uscal(dir, ""), "give a subcommand of uscal: info, simulate,");
  // Other mistakes keep CLI11's own words.
  const CliRun bad_flag = Uscal(dir, "info --bogus x");
  ExpectOneLineError(bad_flag, "--bogus");
  EXPECT_EQ(bad_flag.err.find("subcommand"), std::string::npos) << bad_flag.err;
}

TEST(UscalProgramTest, HelpCitesPapersByAuthorsAndYear) {
  const std::string dir = TempDir("UscalHelpAll");
  const CliRun run = Uscal(dir, "--help-all");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* command : {"detect-lines", "precision", "prager1998", "diagrams"}) {
    EXPECT_NE(run.out.find(command), std::string::npos) << command << " missing from --help-all";
  }
  std::smatch spec_name;
  EXPECT_FALSE(std::regex_search(run.out, spec_name, std::regex(R"(seed 0\d\d|seed's|seeds')")))
      << spec_name.str() << " in:\n" << run.out;
  for (const char* citation : {"Prager et al. 1998", "Yaniv et al. 2011", "Detmer et al. 1994"}) {
    EXPECT_NE(run.out.find(citation), std::string::npos) << citation;
  }
}

TEST(UscalProgramTest, OutDashWritesTextToStandardOutput) {
  const std::string dir = TempDir("UscalOutDash");
  CalibrationRecord calibration;
  calibration.probe_from_image << 0.1, 0, 0, 5, 0, 0.12, 0, -3, 0, 0, 1, 20;
  calibration.error_mm = 0.4;
  WriteCalibrationFile(calibration, CalibrationFormat::kIgstk, dir + "/cal.xml");
  for (const std::string format : {"tfm", "plus", "igstk"}) {
    const CliRun to_file = Uscal(dir, "convert " + dir + "/cal.xml --to " + format + " --out " +
                                          dir + "/converted." + format);
    ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
    const CliRun to_stdout = Uscal(dir, "convert " + dir + "/cal.xml --to " + format + " --out -");
    ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
    const std::string written = ReadWholeFile(dir + "/converted." + format);
    if (format == "tfm") {
      EXPECT_EQ(to_stdout.out, written);
    } else {  // the XML carries the time it was written
      EXPECT_EQ(to_stdout.out.substr(0, 40), written.substr(0, 40));
      EXPECT_NE(to_stdout.out.find("</"), std::string::npos) << to_stdout.out;
    }
    const std::string scene = format == "tfm" ? ", slicer scene plus" : "";
    EXPECT_EQ(to_stdout.err, "wrote - (" + format + scene + ")\n");
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::current_path() / "-"));
}

TEST(UscalProgramTest, DetectLinesOutDashPipesTheCsvAlone) {
  const std::string dir = TempDir("UscalDetectLinesOutDash");
  const std::string scan = SimulatedPlaneScan(dir, 12);
  const std::string flags = "detect-lines " + scan + " --roi 64,48,512,384 --threads 1";
  const CliRun to_file = Uscal(dir, flags + " --out " + dir + "/lines.csv");
  ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
  const CliRun to_stdout = Uscal(dir, flags + " --out -");
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, ReadWholeFile(dir + "/lines.csv"));
  // The summary moves to stderr, word for word.
  EXPECT_EQ(to_stdout.err.substr(0, to_stdout.err.find("wrote")),
            to_file.out.substr(0, to_file.out.find("wrote")));
  EXPECT_NE(to_stdout.err.find("wrote -\n"), std::string::npos) << to_stdout.err;
}

TEST(UscalProgramTest, OutDashIsRefusedWhereTheOutputIsNotText) {
  const std::string dir = TempDir("UscalOutDashRefused");
  ExpectOneLineError(Uscal(dir, "simulate --phantom cambridge --out -"),
                     "--out -: a sequence (binary pixels, and S.truth.json beside it) cannot go to "
                     "standard output; give a file name");
  ExpectOneLineError(Uscal(dir, "simulate --phantom cambridge --contact-sheet -"),
                     "--contact-sheet -: a PNG cannot go to standard output");
  ExpectOneLineError(Uscal(dir, "record --simulated cambridge --frames 2 --out -"),
                     "--out -: a sequence (binary pixels, written as it arrives) cannot go to "
                     "standard output");
  ExpectOneLineError(Uscal(dir, "diagrams --out -"),
                     "--out -: a folder of diagrams cannot go to standard output; give a folder");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::current_path() / "-"));
}

TEST(UscalProgramTest, VerboseLogsTheComponentsTransitions) {
  const std::string dir = TempDir("UscalVerbose");
  const std::string record = "record --simulated cambridge --sim-frames 12 --frames 3 --speed 50 "
                             "--out " + dir + "/r.igs.mha";
  const std::regex transition(R"(info: [A-Za-z]+: [A-Za-z]+ --[A-Za-z]+--> [A-Za-z]+\n)");
  for (const std::string& arguments : {"--verbose " + record, record + " --verbose"}) {
    const CliRun verbose = Uscal(dir, arguments);
    ASSERT_EQ(verbose.exit_code, 0) << verbose.err;
    EXPECT_TRUE(std::regex_search(verbose.err, transition)) << arguments << "\n" << verbose.err;
    EXPECT_NE(verbose.err.find("--RequestStartRecording--> Recording"), std::string::npos)
        << verbose.err;
  }
  const CliRun plain = Uscal(dir, record);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.err.find("-->"), std::string::npos) << plain.err;
}

TEST(UscalProgramTest, PhantomDefinitionByItsBuiltInName) {
  const std::string dir = TempDir("UscalPhantomDefName");
  const CliRun by_name =
      Uscal(dir, "simulate --phantom wire --phantom-def n-wire --frames 8 --out " + dir +
                     "/w.igs.mha");
  ASSERT_EQ(by_name.exit_code, 0) << by_name.err;
  const CliRun by_file = Uscal(dir, "simulate --phantom wire --phantom-def " +
                                        std::string(USCAL_SOURCE_DIR) +
                                        "/resources/phantoms/n-wire.json --frames 8 --out " + dir +
                                        "/f.igs.mha");
  ASSERT_EQ(by_file.exit_code, 0) << by_file.err;
  EXPECT_EQ(ReadWholeFile(dir + "/w.truth.json"), ReadWholeFile(dir + "/f.truth.json"));
  ExpectOneLineError(Uscal(dir, "simulate --phantom wire --phantom-def n-wires --out " + dir +
                                    "/x.igs.mha"),
                     "--phantom-def n-wires: no such file, nor a built-in definition (n-wire, "
                     "n-wire-narrow, three-wire)");
  // A path stays a path: its reader names the file.
  ExpectOneLineError(Uscal(dir, "simulate --phantom wire --phantom-def " + dir +
                                    "/absent.json --out " + dir + "/x.igs.mha"),
                     dir + "/absent.json");
}

}  // namespace
}  // namespace uscal::testing
