// The shared test main: Catch2 v2 with its own session, so that library logging stays silent
// (the libraries default to a null logger) and a passing run prints only Catch's summary.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

int main(int argc, char* argv[]) { return Catch::Session().run(argc, argv); }
