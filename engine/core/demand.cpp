#include "engine/core/demand.hpp"

namespace apo::detail {

void demand_failed(const char* condition, const char* file, int line, const std::string& message) {
  std::string what =
      std::string(file) + ":" + std::to_string(line) + ": APO_DEMAND(" + condition + ") failed";
  if (!message.empty()) what += ": " + message;
  throw InternalError(what);
}

}  // namespace apo::detail
