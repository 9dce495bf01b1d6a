// The doctest runner for the native-only cases (the CLI's pieces that need native libraries).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
