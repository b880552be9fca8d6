// Test entry point. Invalid operations and divisions by zero trap (SIGFPE) instead of
// quietly producing NaN or infinity, so a numerical bug fails the test where it happens.
// Tests that drive a method into overflow on purpose do not need these two traps.
#include <fenv.h>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  feenableexcept(FE_INVALID | FE_DIVBYZERO);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
