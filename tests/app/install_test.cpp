// `cmake --install` (README): the programs, their resources, the desktop entry and the icon
// under the prefix, and the installed programs finding their resources there, wherever
// they are run from.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/util/atomic_file.h"
#include "tests/app/app_test_support.h"

namespace uscal::testing {
namespace {

namespace fs = std::filesystem;

TEST(InstallTest, InstalledProgramsFindTheirResourcesUnderThePrefix) {
  const std::string dir = TempDir("InstallTree");
  const std::string prefix = dir + "/prefix";
  const CliRun install = RunShell(dir, std::string(USCAL_CMAKE_COMMAND) + " --install " +
                                           USCAL_BINARY_DIR + " --prefix " + prefix);
  ASSERT_EQ(install.exit_code, 0) << install.out << install.err;
  const bool studio = fs::exists(StudioPath());
  for (const char* file : {"bin/uscal", "share/uscal/phantoms/n-wire.json",
                           "share/uscal/phantoms/three-wire.json", "share/uscal/icons/uscal.png",
                           "share/uscal/icons/uscal.svg", "share/applications/uscal-studio.desktop",
                           "share/icons/hicolor/scalable/apps/uscal.svg",
                           "share/icons/hicolor/256x256/apps/uscal.png"}) {
    EXPECT_TRUE(fs::exists(prefix + "/" + file)) << file;
  }
  EXPECT_EQ(fs::exists(prefix + "/bin/uscal-studio"), studio);

  // Run from elsewhere, with no hint: the resources are the prefix's.
  const std::string installed = "cd / && env -u USCAL_RESOURCE_DIR " + prefix + "/bin/uscal";
  const CliRun version = RunShell(dir, installed + " --version");
  ASSERT_EQ(version.exit_code, 0) << version.err;
  EXPECT_NE(version.out.find("\nresources: " + prefix + "/share/uscal\n"), std::string::npos)
      << version.out;
  const CliRun simulate = RunShell(dir, installed + " simulate --phantom wire --phantom-def n-wire "
                                                    "--frames 6 --out " + dir + "/w.igs.mha");
  EXPECT_EQ(simulate.exit_code, 0) << simulate.err;
  if (studio) {
    const CliRun studio_version = RunShell(dir, "cd / && env -u USCAL_RESOURCE_DIR -u DISPLAY " +
                                                    prefix + "/bin/uscal-studio --version");
    ASSERT_EQ(studio_version.exit_code, 0) << studio_version.err;
    EXPECT_NE(studio_version.out.find("\nresources: " + prefix + "/share/uscal\n"),
              std::string::npos)
        << studio_version.out;
  }
  // The desktop entry is valid where the freedesktop validator is installed.
  if (RunShell(dir, "command -v desktop-file-validate").exit_code == 0) {
    const CliRun valid = RunShell(dir, "desktop-file-validate " + prefix +
                                           "/share/applications/uscal-studio.desktop");
    EXPECT_EQ(valid.exit_code, 0) << valid.out << valid.err;
  }
  fs::remove_all(prefix);
}

}  // namespace
}  // namespace uscal::testing
