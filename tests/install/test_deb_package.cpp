// The Debian package: `cpack -G DEB` of the build tree holds the four programs
// and their data under /usr, its Depends come from dpkg-shlibdeps, and the
// tree it unpacks runs where it lands (its data found beside the programs).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "command.h"
#include "installed_tree.h"

namespace fs = std::filesystem;
using namespace shoal::test;

namespace {

TEST(DebPackage, HoldsTheProgramsAndTheirDataAndDependsOnTheLibrariesTheyLink) {
  const std::string dir = scratch_dir("deb");
  const CommandResult pack =
      run_command({SHOAL_CPACK, "-G", "DEB", "--config",
                   std::string(SHOAL_BUILD_DIR) + "/CPackConfig.cmake", "-B", dir});
  ASSERT_EQ(pack.exit_code, 0) << pack.output;
  std::string deb;
  for (const auto& f : file_names(dir))
    if (f.rfind("shoal_", 0) == 0 && f.size() > 4 && f.substr(f.size() - 4) == ".deb") {
      EXPECT_TRUE(deb.empty()) << "two packages: " << deb << " and " << f;
      deb = dir + "/" + f;
    }
  ASSERT_FALSE(deb.empty()) << "no shoal_*.deb in " << dir << ":\n" << pack.output;

  // dpkg-shlibdeps found what the programs link; the Discovery Server is named by hand.
  const CommandResult depends = run_command({"dpkg-deb", "-f", deb, "Depends"});
  ASSERT_EQ(depends.exit_code, 0) << depends.output;
  for (const char* p :
       {"libfastrtps2.9", "libfastcdr1", "libyaml-cpp0.7", "libstdc++6", "libc6", "fastdds-tools"})
    EXPECT_NE(depends.output.find(p), std::string::npos)
        << p << " not in Depends: " << depends.output;

  const CommandResult contents = run_command({"dpkg-deb", "-c", deb});
  ASSERT_EQ(contents.exit_code, 0) << contents.output;
  for (const char* f :
       {"./usr/bin/shoal\n", "./usr/bin/shoal-sim\n", "./usr/bin/shoal-agent\n",
        "./usr/bin/shoal-coordinator\n", "./usr/share/shoal/profiles/default.xml\n",
        "./usr/share/shoal/profiles/udp.xml\n", "./usr/share/shoal/scenarios/paper-head-on.yaml\n"})
    EXPECT_NE(contents.output.find(f), std::string::npos) << f << " not in the package";
  EXPECT_EQ(contents.output.find("_tests"), std::string::npos) << "test programs packaged";
  EXPECT_EQ(contents.output.find("shoal-bench"), std::string::npos) << "benchmarks packaged";

  // Unpacked anywhere, its launcher finds its own scenarios.
  const std::string root = dir + "/root";
  const CommandResult unpack = run_command({"dpkg-deb", "-x", deb, root});
  ASSERT_EQ(unpack.exit_code, 0) << unpack.output;
  const CommandResult validate = run_command({root + "/usr/bin/shoal", "validate", "one-troop"});
  EXPECT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find(root + "/usr/share/shoal/scenarios/one-troop.yaml: ok"),
            std::string::npos)
      << validate.output;
  fs::remove_all(dir);
}

}  // namespace
