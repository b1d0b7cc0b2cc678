// The plumbing shared by the commands (engine/cli/command.cpp), end to end: an output named with --out is
// written to a temporary file and renamed, and only ever replaces a regular file. A FIFO, a symbolic
// link or a device node keeps what it is; a directory or a missing folder is a clear exit 2.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;
using apo::testing::run_apo;

const std::string kDemonstration = std::string(APO_SOURCE_DIR) + "/examples/corner/demonstration.yaml";

class OutputFile : public ::testing::Test {
 protected:
  // Runs `apo plan` of the corner example with --out `out`; expects exit 2 and returns standard error.
  std::string refused(const fs::path& out) {
    const auto r = run_apo({"plan", kDemonstration, "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
    // No temporary is left beside it.
    for (const auto& entry : fs::directory_iterator(dir_))
      EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
    return r.err;
  }
  const apo::testing::ScratchFolder scratch_{"command-test"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(OutputFile, RegularFileIsReplaced) {
  { std::ofstream(dir_ / "program.json") << "old"; }
  const auto r = run_apo({"plan", kDemonstration, "--out", (dir_ / "program.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(apo::testing::read_text(dir_ / "program.json").find("\"tasks\""), std::string::npos);
}

TEST_F(OutputFile, FifoIsNotReplaced) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_NE(refused(dir_ / "fifo").find("a FIFO, not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir_ / "fifo")));
}

TEST_F(OutputFile, SymbolicLinkIsNotReplacedNorFollowed) {
  { std::ofstream(dir_ / "target") << "kept"; }
  fs::create_symlink(dir_ / "target", dir_ / "link.json");
  EXPECT_NE(refused(dir_ / "link.json").find("a symbolic link, not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link.json")));
  EXPECT_EQ(apo::testing::read_text(dir_ / "target"), "kept");
}

TEST_F(OutputFile, DeviceNodeIsNotReplaced) {
  // A node of the null device in the scratch folder (root only: elsewhere mknod is refused).
  if (::mknod((dir_ / "null").c_str(), S_IFCHR | 0600, makedev(1, 3)) != 0)
    GTEST_SKIP() << "cannot make a device node here";
  EXPECT_NE(refused(dir_ / "null").find("a character device, not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(dir_ / "null")));
}

TEST_F(OutputFile, DirectoryIsNamedAsOne) {
  // It said "cannot write the output file: Success".
  fs::create_directories(dir_ / "out");
  const std::string err = refused(dir_ / "out");
  EXPECT_NE(err.find("the output path is a directory"), std::string::npos) << err;
  EXPECT_EQ(err.find("Success"), std::string::npos) << err;
}

TEST_F(OutputFile, MissingFolderIsNamed) {
  EXPECT_NE(refused(dir_ / "no" / "program.json").find("does not exist"), std::string::npos);
}

}  // namespace
