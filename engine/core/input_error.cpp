#include "engine/core/input_error.hpp"

#include <utility>

namespace apo {

std::string SourceLocation::str() const {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

InputError::InputError(SourceLocation where, std::string message, std::vector<std::string> context)
    : std::runtime_error(format(where, message, context)),
      where_(std::move(where)),
      message_(std::move(message)),
      context_(std::move(context)) {}

InputError InputError::with_context(std::string line) const {
  std::vector<std::string> context = context_;
  context.push_back(std::move(line));
  return InputError(where_, message_, std::move(context));
}

std::string InputError::format(const SourceLocation& where, const std::string& message,
                               const std::vector<std::string>& context) {
  std::string out = where.str();
  if (!out.empty()) out += ": ";
  out += message;
  for (const auto& line : context) out += "\n  " + line;
  return out;
}

}  // namespace apo
