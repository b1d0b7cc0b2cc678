// `apo classify`: classifies contact-direction sets read from standard input, one case a line, into the
// ten assembly relations (DESIGN.md).
//
//   input line:  normals `x y z` separated by `;` (an empty or blank line is the no-contact case S)
//   output line: `E 1 0 2`, or with --json
//                `{"relation": "E", "dof": {"maintaining": 1, "detaching": 0, "constraining": 2}}`
//
// The whole input is validated before anything is printed: a malformed line stops the command with
// `<stdin>:LINE:COLUMN: message` on standard error, exit 2, and no output at all (all-or-nothing), so a
// consumer never mistakes a prefix of the answers for all of them. A normal is three finite numbers, not
// all zero; an empty item (`1 0 0;;0 1 0`, or a trailing `;`) is an error too.
//
// --angle-tolerance DEG groups normals within DEG degrees (default: slot contact-angle-tolerance of frame
// `parameters` in the knowledge base's parameters.yaml when there is one, else 2 degrees).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/cli/command.hpp"
#include "engine/core/input_error.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/recognition/parameters.hpp"

namespace {

namespace fs = std::filesystem;
using apo::InputError;
using apo::SourceLocation;

constexpr const char* kStdin = "<stdin>";

struct ClassifyOptions {
  apo::cli::CommonOptions common;
  std::optional<double> angle_tolerance_deg;
};

// All of standard input.
std::string read_stdin() {
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, stdin)) > 0) text.append(buffer, got);
  return text;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Parses one input line (without its newline) into normals; `line_number` is 1-based. Throws InputError
// naming the line and the 1-based column of the fault.
std::vector<Eigen::Vector3d> parse_line(std::string_view line, int line_number) {
  std::vector<Eigen::Vector3d> normals;
  auto fail = [&](std::size_t at, const std::string& message) -> InputError {
    return InputError({kStdin, line_number, static_cast<int>(at) + 1}, message);
  };
  // A blank line is the no-contact case.
  std::size_t first = 0;
  while (first < line.size() && is_blank(line[first])) ++first;
  if (first == line.size()) return normals;
  // Items separated by ';', each three numbers separated by blanks.
  std::size_t item_start = 0;
  for (;;) {
    const std::size_t item_end = std::min(line.find(';', item_start), line.size());
    Eigen::Vector3d n;
    int count = 0;
    std::size_t pos = item_start;
    std::size_t first_number = std::string_view::npos;
    for (;;) {
      while (pos < item_end && is_blank(line[pos])) ++pos;
      if (pos == item_end) break;
      std::size_t end = pos;
      while (end < item_end && !is_blank(line[end])) ++end;
      if (count == 3)
        throw fail(pos, "a normal has more than three coordinates: '" +
                            std::string(line.substr(pos, end - pos)) + "'");
      double value = 0.0;
      const char* begin = line.data() + pos;
      const char* stop = line.data() + end;
      if (*begin == '+' && begin + 1 < stop && begin[1] != '-' && begin[1] != '+')
        ++begin;  // from_chars takes no '+'
      const auto [ptr, ec] = std::from_chars(begin, stop, value);
      if (ec == std::errc::result_out_of_range) {
        throw fail(pos, "coordinate out of range: '" + std::string(line.substr(pos, end - pos)) + "'");
      }
      if (ec != std::errc() || ptr != stop) {
        throw fail(pos, "expected a number, found '" + std::string(line.substr(pos, end - pos)) + "'");
      }
      if (!std::isfinite(value)) {
        throw fail(pos, "coordinate is not finite: '" + std::string(line.substr(pos, end - pos)) + "'");
      }
      if (first_number == std::string_view::npos) first_number = pos;
      n[count++] = value;
      pos = end;
    }
    if (count == 0) throw fail(item_start, "empty normal (expected 'x y z' between ';')");
    if (count < 3)
      throw fail(first_number, "a normal needs three coordinates 'x y z', found " + std::to_string(count));
    if (n.isZero(0.0)) throw fail(first_number, "zero normal: a contact direction needs a length");
    if (!(n.norm() > 0.0) || !std::isfinite(n.norm())) {
      throw fail(first_number, "normal too small or too large to have a direction");
    }
    normals.push_back(n);
    if (item_end == line.size()) break;
    item_start = item_end + 1;
  }
  return normals;
}

// The angle tolerance (radians) of the knowledge base's parameters.yaml, read by the one reader of frame
// `parameters` (so a value every other command refuses is refused here too), else the classifier's
// default. A missing default knowledge base is no error here (classify needs none); a --kb that does not
// exist is.
double kb_tolerance(const apo::cli::CommonOptions& common) {
  fs::path dir;
  if (!common.kb_dir.empty()) {
    dir = apo::cli::resolve_kb_dir(common);
  } else {
    try {
      dir = apo::cli::resolve_kb_dir(common);
    } catch (const InputError&) {
      return apo::geometry::kDefaultAngleTolerance;
    }
  }
  const fs::path file = dir / "parameters.yaml";
  if (!fs::exists(file)) return apo::geometry::kDefaultAngleTolerance;
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  // Only this file is read: classify does not depend on the rest of the knowledge base being sound.
  const auto kb = apo::frames::KnowledgeBase::from_text(text.str(), file.string());
  if (kb.find("parameters") == nullptr) return apo::geometry::kDefaultAngleTolerance;
  return apo::recognition::Parameters::from_knowledge_base(kb).contact.angle;
}

void run_classify(const ClassifyOptions& options) {
  // The tolerance: the flag's, checked here, else the knowledge base's, checked by its reader.
  double tolerance = 0.0;
  if (options.angle_tolerance_deg) {
    if (!(*options.angle_tolerance_deg >= 0.0 && *options.angle_tolerance_deg < 45.0)) {
      throw InputError({"--angle-tolerance"},
                       "the angle tolerance must be at least 0 and below 45 degrees, found " +
                           std::to_string(*options.angle_tolerance_deg));
    }
    tolerance = apo::geometry::radians(*options.angle_tolerance_deg);
  } else {
    tolerance = kb_tolerance(options.common);
  }

  // Parse every line first, so that bad input prints nothing.
  const std::string input = read_stdin();
  std::vector<std::vector<Eigen::Vector3d>> cases;
  std::size_t start = 0;
  int line_number = 0;
  while (start < input.size()) {
    std::size_t end = input.find('\n', start);
    if (end == std::string::npos) end = input.size();
    cases.push_back(parse_line(std::string_view(input).substr(start, end - start), ++line_number));
    start = end + 1;
  }

  // Classify and print, one line a case.
  std::string out;
  out.reserve(cases.size() * (options.common.json ? 90 : 8));
  for (const auto& normals : cases) {
    const auto c = apo::geometry::classify(normals, tolerance);
    const char letter = apo::geometry::relation_letter(c.relation);
    const auto digit = [](int d) { return static_cast<char>('0' + d); };
    // The two formats differ only in what stands around the four fields.
    static constexpr const char* kJson[] = {"{\"relation\": \"", "\", \"dof\": {\"maintaining\": ",
                                            ", \"detaching\": ", ", \"constraining\": ", "}}\n"};
    static constexpr const char* kText[] = {"", " ", " ", " ", "\n"};
    const char* const* around = options.common.json ? kJson : kText;
    out += around[0];
    out += letter;
    out += around[1];
    out += digit(c.dof.maintaining);
    out += around[2];
    out += digit(c.dof.detaching);
    out += around[3];
    out += digit(c.dof.constraining);
    out += around[4];
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
}

void setup_classify(CLI::App& apo, apo::cli::Context&) {
  auto options = std::make_shared<ClassifyOptions>();
  auto* sub = apo.add_subcommand(
      "classify",
      "classify contact directions read from standard input (one case a line, normals 'x y z' separated by "
      "';', an empty line for no contact) into the ten assembly relations");
  apo::cli::add_common_options(*sub, options->common);
  sub->add_option("--angle-tolerance", options->angle_tolerance_deg,
                  "normals within this angle (degrees) are one direction (default: contact-angle-tolerance "
                  "of kb/parameters.yaml, else 2)");
  sub->callback([options] { run_classify(*options); });
}

}  // namespace
APO_REGISTER_COMMAND(setup_classify);
