#pragma once
// Two kinds of failure reach the user (README.md's note on bad input):
//  - InputError: something the user gave us is wrong; exit status 2, one line naming the file
//    (and line or glTF element) and what is wrong.
//  - InternalError: we could not do the work (no GL context, out of memory, a broken invariant);
//    exit status 1 with the reason.
#include <sstream>
#include <stdexcept>
#include <string>

namespace dayflux {

class InputError : public std::runtime_error {
 public:
  // `where` is the file (or "option --x"), `detail` the line/element, may be empty.
  InputError(const std::string& where, const std::string& detail, const std::string& what)
      : std::runtime_error(format(where, detail, what)) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

 private:
  static std::string format(const std::string& where, const std::string& detail,
                            const std::string& what) {
    std::string s = where;
    if (!detail.empty()) s += ": " + detail;
    return s + ": " + what;
  }
};

class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
[[noreturn]] inline void checkFailed(const char* file, int line, const std::string& message) {
  std::ostringstream s;
  s << file << ":" << line << ": check failed: " << message;
  throw InternalError(s.str());
}
}  // namespace detail

}  // namespace dayflux

// Checks of our own invariants (not of user input): they carry file and line, and the
// two-value forms print both values.
#define DAYFLUX_CHECK(cond) \
  do { \
    if (!(cond)) ::dayflux::detail::checkFailed(__FILE__, __LINE__, #cond); \
  } while (0)

#define DAYFLUX_CHECK_OP(a, op, b) \
  do { \
    const auto& dayflux_a_ = (a); \
    const auto& dayflux_b_ = (b); \
    if (!(dayflux_a_ op dayflux_b_)) { \
      std::ostringstream dayflux_s_; \
      dayflux_s_ << #a " " #op " " #b " (" << dayflux_a_ << " vs " << dayflux_b_ << ")"; \
      ::dayflux::detail::checkFailed(__FILE__, __LINE__, dayflux_s_.str()); \
    } \
  } while (0)

#define DAYFLUX_CHECK_EQ(a, b) DAYFLUX_CHECK_OP(a, ==, b)
#define DAYFLUX_CHECK_LT(a, b) DAYFLUX_CHECK_OP(a, <, b)
#define DAYFLUX_CHECK_LE(a, b) DAYFLUX_CHECK_OP(a, <=, b)
#define DAYFLUX_CHECK_GT(a, b) DAYFLUX_CHECK_OP(a, >, b)
#define DAYFLUX_CHECK_GE(a, b) DAYFLUX_CHECK_OP(a, >=, b)
