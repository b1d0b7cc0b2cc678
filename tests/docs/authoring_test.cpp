// Runs docs/authoring.md as a script, so that the guide cannot rot: every file it shows is written and
// every command it shows is run, in the order of the page, in one scratch folder holding copies of the
// shipped kb/, models/ and examples/ and with `apo` on the PATH. What the page says a command prints and
// how it exits is what the command must print and how it must exit.
//
// The page's conventions (stated again at its end, for authors):
//   <!-- file: PATH -->    on the line before a fenced block: the block is the content of PATH.
//   <!-- source: PATH -->  on the line before a fenced block: the block is the whole of the project's
//                          file PATH (a test that is compiled and run), and must stay so.
//   ```console             a block of commands: a line `$ CMD` runs CMD (with `\` continuing it on the
//                          next line) through bash, standard error merged into standard output; the
//                          lines up to the next `$ ` are what it prints, where `...` alone on a line
//                          stands for any number of lines and a line ending in ` ...` for any rest of
//                          that line; a last line `[exit N]` is its exit status (0 when absent).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/scratch_folder.hpp"

namespace {

namespace fs = std::filesystem;

struct Command {
  int line = 0;  // Where `$ ` is written in the page.
  std::string text;
  std::vector<std::string> expected;
  int exit_code = 0;
};

struct FileBlock {
  int line = 0;
  std::string path;
  std::string content;
  bool is_source = false;  // A file of the project that the block must equal, not one to write.
};

// One step of the page, in order: a file to write or a command to run.
struct Step {
  bool is_file = false;
  FileBlock file;
  Command command;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  return lines;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The commands of one console block (lines between the fences; `first` is the page line of lines[0]).
std::vector<Command> parse_console(const std::vector<std::string>& lines, int first) {
  std::vector<Command> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (starts_with(l, "$ ")) {
      Command c;
      c.line = first + static_cast<int>(i);
      c.text = l.substr(2);
      // A trailing backslash continues the command on the next line.
      while (!c.text.empty() && c.text.back() == '\\' && i + 1 < lines.size()) {
        c.text.back() = '\n';
        c.text += lines[++i];
      }
      out.push_back(std::move(c));
    } else if (!out.empty()) {
      if (starts_with(l, "[exit ") && l.back() == ']') {
        out.back().exit_code = std::stoi(l.substr(6, l.size() - 7));
      } else {
        out.back().expected.push_back(l);
      }
    }
  }
  return out;
}

std::vector<Step> parse_page(const std::string& text) {
  const std::vector<std::string> lines = split_lines(text);
  std::vector<Step> steps;
  std::string pending_file;
  bool pending_source = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    for (const char* marker : {"<!-- file: ", "<!-- source: "}) {
      if (!starts_with(l, marker)) continue;
      const std::size_t from = std::string(marker).size();
      const auto end = l.find(" -->");
      pending_file = l.substr(from, end == std::string::npos ? std::string::npos : end - from);
      pending_source = std::string(marker) == "<!-- source: ";
    }
    if (starts_with(l, "<!-- ")) continue;
    if (!starts_with(l, "```")) continue;
    // A fenced block: collect it up to its closing fence.
    const std::string info = l.substr(3);
    const int first = static_cast<int>(i) + 2;
    std::vector<std::string> body;
    for (++i; i < lines.size() && !starts_with(lines[i], "```"); ++i) body.push_back(lines[i]);
    if (!pending_file.empty()) {
      Step s;
      s.is_file = true;
      s.file.line = first - 1;
      s.file.path = pending_file;
      s.file.is_source = pending_source;
      for (const auto& b : body) s.file.content += b + "\n";
      steps.push_back(std::move(s));
      pending_file.clear();
    } else if (info == "console") {
      for (auto& c : parse_console(body, first)) {
        Step s;
        s.command = std::move(c);
        steps.push_back(std::move(s));
      }
    }
  }
  return steps;
}

// True when `actual` matches the expected lines (`...` any lines, `X ...` a line starting with X).
bool matches(const std::vector<std::string>& expected, std::size_t e, const std::vector<std::string>& actual,
             std::size_t a) {
  if (e == expected.size()) return a == actual.size();
  if (expected[e] == "...") {
    for (std::size_t k = a; k <= actual.size(); ++k) {
      if (matches(expected, e + 1, actual, k)) return true;
    }
    return false;
  }
  if (a == actual.size()) return false;
  const std::string& x = expected[e];
  const bool prefix = x.size() >= 4 && x.compare(x.size() - 4, 4, " ...") == 0;
  const bool same = prefix ? starts_with(actual[a], x.substr(0, x.size() - 4)) : actual[a] == x;
  return same && matches(expected, e + 1, actual, a + 1);
}

int run_in(const fs::path& dir, const std::string& command, std::string* output) {
  const fs::path script = dir / ".step.sh", out = dir / ".step.out";
  { std::ofstream(script) << "set -o pipefail\n" << command << "\n"; }
  const std::string line = "cd '" + dir.string() + "' && PATH='" + (dir / ".bin").string() +
                           "':\"$PATH\" bash .step.sh > .step.out 2>&1";
  const int status = std::system(line.c_str());
  *output = read_text(out);
  fs::remove(script);
  fs::remove(out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class AuthoringGuide : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_ / ".bin");
    for (const char* folder : {"kb", "models", "examples"}) {
      fs::copy(fs::path(APO_SOURCE_DIR) / folder, dir_ / folder, fs::copy_options::recursive);
    }
    fs::create_symlink(APO_BINARY, dir_ / ".bin" / "apo");
  }
  const apo::testing::ScratchFolder scratch_{"guide"};
  const fs::path& dir_ = scratch_.path();
};

TEST(AuthoringGuidePage, ConventionsParseFilesCommandsOutputsAndExitStatus) {
  const std::string page =
      "<!-- file: a/b.yaml -->\n"
      "```yaml\n"
      "frame: x\n"
      "```\n"
      "<!-- source: c.cpp -->\n"
      "```cpp\n"
      "int x;\n"
      "```\n"
      "```console\n"
      "$ echo one \\\n"
      "  two\n"
      "one two\n"
      "$ false\n"
      "[exit 1]\n"
      "```\n";
  const auto steps = parse_page(page);
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_TRUE(steps[0].is_file);
  EXPECT_FALSE(steps[0].file.is_source);
  EXPECT_EQ(steps[0].file.path, "a/b.yaml");
  EXPECT_EQ(steps[0].file.content, "frame: x\n");
  EXPECT_TRUE(steps[1].file.is_source);
  EXPECT_EQ(steps[1].file.path, "c.cpp");
  EXPECT_EQ(steps[2].command.text, "echo one \n  two");
  EXPECT_EQ(steps[2].command.line, 10);
  EXPECT_EQ(steps[2].command.expected, std::vector<std::string>{"one two"});
  EXPECT_EQ(steps[3].command.exit_code, 1);
  // Elision: `...` any lines, a trailing ` ...` any rest of a line.
  EXPECT_TRUE(matches({"a", "...", "d"}, 0, {"a", "b", "c", "d"}, 0));
  EXPECT_TRUE(matches({"a ..."}, 0, {"a b c"}, 0));
  EXPECT_FALSE(matches({"a", "d"}, 0, {"a", "b", "d"}, 0));
  EXPECT_FALSE(matches({"b ..."}, 0, {"a b"}, 0));
}

TEST_F(AuthoringGuide, EveryFileItShowsIsWrittenAndEveryCommandPrintsAndExitsAsItSays) {
  const std::string page_path = std::string(APO_SOURCE_DIR) + "/docs/authoring.md";
  const auto steps = parse_page(read_text(page_path));
  ASSERT_GT(steps.size(), 10u) << page_path << " shows too few commands to be a guide";
  for (const Step& s : steps) {
    if (s.is_file && s.file.is_source) {
      EXPECT_EQ(s.file.content, read_text(fs::path(APO_SOURCE_DIR) / s.file.path))
          << page_path << ":" << s.file.line << ": the block is no longer " << s.file.path;
      continue;
    }
    if (s.is_file) {
      const fs::path p = dir_ / s.file.path;
      fs::create_directories(p.parent_path());
      std::ofstream(p, std::ios::binary) << s.file.content;
      continue;
    }
    std::string output;
    const int code = run_in(dir_, s.command.text, &output);
    EXPECT_EQ(code, s.command.exit_code)
        << page_path << ":" << s.command.line << ": $ " << s.command.text << "\n"
        << output;
    EXPECT_TRUE(matches(s.command.expected, 0, split_lines(output), 0))
        << page_path << ":" << s.command.line << ": $ " << s.command.text << "\nprinted:\n"
        << output;
  }
}

}  // namespace
