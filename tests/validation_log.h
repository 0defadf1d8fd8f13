#pragma once
// Validation cases record what they measured, so docs/validation.md is written from a test run
// (scripts/validation_report.py) and cannot drift from what the suite checks. With
// DAYFLUX_VALIDATION_LOG naming a file, every CHECK_VALIDATION appends one JSON line to it: the
// case, what it checks, its independent source, the quantity, the reference, the value measured
// and the relative tolerance. Without it, CHECK_VALIDATION is a plain relative CHECK.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

namespace dayflux::test {

struct ValidationCase {
  const char* section;  // the heading in docs/validation.md
  const char* name;     // the case
  const char* checks;   // what it checks, in a sentence
  const char* source;   // where the reference comes from (never the code under test)
};

// `absolute`: the tolerance is a difference (tabulated digits), not a ratio.
void logValidation(const ValidationCase& c, const std::string& quantity, double measured,
                   double expected, double tolerance, bool absolute = false);

}  // namespace dayflux::test

// Checks measured against expected within a relative tolerance, and records it.
#define CHECK_VALIDATION(validation_case, quantity, measured, expected, tolerance)              \
  do {                                                                                           \
    const double dayflux_measured_ = (measured), dayflux_expected_ = (expected);                 \
    ::dayflux::test::logValidation(validation_case, quantity, dayflux_measured_,                 \
                                   dayflux_expected_, tolerance);                                \
    CHECK(dayflux_measured_ == doctest::Approx(dayflux_expected_).epsilon(tolerance).scale(0));  \
  } while (0)

// The same with an absolute tolerance (a table's last digit).
#define CHECK_VALIDATION_ABS(validation_case, quantity, measured, expected, tolerance)          \
  do {                                                                                           \
    const double dayflux_measured_ = (measured), dayflux_expected_ = (expected);                 \
    ::dayflux::test::logValidation(validation_case, quantity, dayflux_measured_,                 \
                                   dayflux_expected_, tolerance, true);                          \
    CHECK(std::abs(dayflux_measured_ - dayflux_expected_) <= (tolerance));                       \
  } while (0)
