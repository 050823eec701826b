#include <gtest/gtest.h>
TEST(Placeholder, Build) { EXPECT_TRUE(true); }
