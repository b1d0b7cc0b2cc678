// Opening user files: only regular files are read; a directory, a FIFO, a device, a symbolic-link loop
// or a file over the size limit is an apo::InputError naming the path and saying what it is instead,
// at once (no read of the zero device, no wait for a FIFO's writer).
#include "engine/core/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/core/input_error.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::core {
namespace {

namespace fs = std::filesystem;

class InputFileTest : public ::testing::Test {
 protected:
  const apo::testing::ScratchFolder scratch_{"input-file-test"};
  const fs::path& dir_ = scratch_.path();
};

// The message of the InputError that reading `path` throws ("" when none).
std::string refusal(const fs::path& path, std::uintmax_t max_bytes = kMaxInputFileBytes) {
  try {
    read_input_file(path, "world-model file", max_bytes);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path.string());
    return e.what();
  }
  return "";
}

TEST_F(InputFileTest, RegularFileIsReadWhole) {
  const std::string text(200000, 'x');
  std::ofstream(dir_ / "a.yaml") << text;
  EXPECT_EQ(read_input_file(dir_ / "a.yaml", "world-model file"), text);
  EXPECT_NO_THROW(require_input_file(dir_ / "a.yaml", "world-model file"));
}

TEST_F(InputFileTest, SymbolicLinkToARegularFileIsFollowed) {
  std::ofstream(dir_ / "a.yaml") << "world: w\n";
  fs::create_symlink(dir_ / "a.yaml", dir_ / "link.yaml");
  EXPECT_EQ(read_input_file(dir_ / "link.yaml", "world-model file"), "world: w\n");
}

TEST_F(InputFileTest, DirectoryIsRefusedAsADirectory) {
  const std::string message = refusal(dir_);
  EXPECT_NE(message.find("world-model file is a directory"), std::string::npos) << message;
}

TEST_F(InputFileTest, MissingFileSaysItDoesNotExist) {
  const std::string message = refusal(dir_ / "nowhere.yaml");
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(InputFileTest, FifoIsRefusedWithoutWaitingForAWriter) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  const std::string message = refusal(dir_ / "fifo");
  EXPECT_NE(message.find("is not a regular file (a FIFO)"), std::string::npos) << message;
}

TEST_F(InputFileTest, ZeroAndRandomDevicesAreRefusedUnread) {
  for (const char* device : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    if (!fs::exists(device)) continue;
    const std::string message = refusal(device);
    EXPECT_NE(message.find("is not a regular file (a character device)"), std::string::npos) << message;
  }
  // Through a symbolic link too: the link is followed to what it names.
  fs::create_symlink("/dev/zero", dir_ / "depth.png");
  EXPECT_NE(refusal(dir_ / "depth.png").find("character device"), std::string::npos);
}

TEST_F(InputFileTest, SymbolicLinkLoopIsRefused) {
  fs::create_symlink(dir_ / "b", dir_ / "a");
  fs::create_symlink(dir_ / "a", dir_ / "b");
  const std::string message = refusal(dir_ / "a");
  EXPECT_NE(message.find("loop of symbolic links"), std::string::npos) << message;
}

TEST_F(InputFileTest, FileOverTheSizeLimitIsRefusedBeforeReading) {
  std::ofstream(dir_ / "big.yaml") << std::string(1001, 'x');
  const std::string message = refusal(dir_ / "big.yaml", 1000);
  EXPECT_NE(message.find("1001 bytes, more than the limit of 1000"), std::string::npos) << message;
  EXPECT_EQ(read_input_file(dir_ / "big.yaml", "world-model file", 1001).size(), 1001u);
  EXPECT_THROW(require_input_file(dir_ / "big.yaml", "mesh file", 1000), InputError);
}

// The names that input and output refusals both use, checked on the file system's own answer for each
// kind of path that can be made here.
TEST_F(InputFileTest, FileTypeNameSaysWhatAPathIs) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  fs::create_symlink(dir_ / "fifo", dir_ / "link");
  std::ofstream(dir_ / "plain") << "x";
  EXPECT_EQ(file_type_name(fs::symlink_status(dir_ / "fifo").type()), "a FIFO");
  EXPECT_EQ(file_type_name(fs::symlink_status(dir_ / "link").type()), "a symbolic link");
  EXPECT_EQ(file_type_name(fs::symlink_status(dir_).type()), "a directory");
  EXPECT_EQ(file_type_name(fs::symlink_status("/dev/null").type()), "a character device");
  EXPECT_EQ(file_type_name(fs::symlink_status(dir_ / "plain").type()), "");
  EXPECT_EQ(file_type_name(fs::file_type::block), "a block device");
  EXPECT_EQ(file_type_name(fs::file_type::socket), "a socket");
}

}  // namespace
}  // namespace apo::core
