// apo::InternalError and APO_DEMAND: the failure kind for a broken invariant of apo itself (a bug, never
// the user's fault). APO_DEMAND(condition) stays on in every build, release and test alike, so the tests
// exercise the checks that guard the code. It throws InternalError, which the `apo` command reports as
// "apo: internal error: ..." with exit status 3; a demon or a frame operation passes it through unchanged
// (it is not turned into bad input at a frame-file position).
#pragma once

#include <stdexcept>
#include <string>

namespace apo {

/// A bug in apo: an invariant that the code itself must keep did not hold. what() names the condition
/// and the source place of the check.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
/// Throws InternalError "file:line: APO_DEMAND(condition) failed[: message]". Used by APO_DEMAND only.
[[noreturn]] void demand_failed(const char* condition, const char* file, int line,
                                const std::string& message);
}  // namespace detail

}  // namespace apo

/// Checks an invariant of apo's own code in every build; throws apo::InternalError when it is false.
/// An optional second argument is a message (a std::string or a string literal) saying what was seen.
#define APO_DEMAND(condition, ...)                                                            \
  do {                                                                                        \
    if (!(condition)) [[unlikely]]                                                            \
      ::apo::detail::demand_failed(#condition, __FILE__, __LINE__, std::string{__VA_ARGS__}); \
  } while (false)
