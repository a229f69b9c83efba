// The Catch2 main of tests that may report SKIPPED (skip.hpp): Catch's result, or 77 if a case skipped.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "skip.hpp"

int main(int argc, char* argv[]) { return swarmsim::test::exit_code(Catch::Session().run(argc, argv)); }
