// The doctest runner for the core suite; built natively and with emcc (run by node).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
