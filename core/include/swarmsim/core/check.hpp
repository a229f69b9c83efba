#pragma once
// Always-on checks of invariants (as Drake's DRAKE_DEMAND / DRAKE_THROW_UNLESS), compiled in every build
// type, NDEBUG too: for what must hold whatever a scenario or a peer's sample is (an index into an array
// sized by an enum, a value an edge check has already bounded). Not for bad input: that is an error
// naming what and where (docs/ARCHITECTURE.md section 5).
//  SWARMSIM_DEMAND(cond):       a broken invariant of this process: message to stderr, then std::abort().
//  SWARMSIM_THROW_UNLESS(cond): a broken precondition a caller can recover from: std::logic_error.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#define SWARMSIM_CHECK_STR2(x) #x
#define SWARMSIM_CHECK_STR(x) SWARMSIM_CHECK_STR2(x)
#define SWARMSIM_CHECK_WHAT(kind, cond) kind " (" #cond ") at " __FILE__ ":" SWARMSIM_CHECK_STR(__LINE__)

namespace swarmsim::check {
[[noreturn]] inline void demand_failed(const char* what) noexcept {
  std::fputs("swarmsim: ", stderr);  // the text is a literal: nothing to format
  std::fputs(what, stderr);
  std::fputs("\n", stderr);
  std::abort();
}
}  // namespace swarmsim::check

#define SWARMSIM_DEMAND(cond)                                                                      \
  do {                                                                                             \
    if (!(cond)) [[unlikely]]                                                                      \
      ::swarmsim::check::demand_failed(SWARMSIM_CHECK_WHAT("failed demand", cond));                \
  } while (false)

#define SWARMSIM_THROW_UNLESS(cond)                                                                \
  do {                                                                                             \
    if (!(cond)) [[unlikely]]                                                                      \
      throw std::logic_error(SWARMSIM_CHECK_WHAT("failed condition", cond));                       \
  } while (false)
