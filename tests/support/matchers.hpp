#pragma once
// Small helpers shared by the tests.

#include <gtest/gtest.h>

#include <string>

#include "colibri/core/errors.hpp"

/// Expects `stmt` to throw an exception derived from `type` whose message
/// contains every one of the given fragments.
#define COLIBRI_EXPECT_THROW_WITH(stmt, type, ...)                                   \
  do {                                                                               \
    bool thrown_ = false;                                                            \
    try {                                                                            \
      stmt;                                                                          \
    } catch (const type& e_) {                                                       \
      thrown_ = true;                                                                \
      const std::string msg_ = e_.what();                                            \
      for (const char* frag_ : {__VA_ARGS__})                                        \
        EXPECT_NE(msg_.find(frag_), std::string::npos)                               \
            << "message lacks '" << frag_ << "': " << msg_;                          \
    }                                                                                \
    EXPECT_TRUE(thrown_) << "expected " #type " from " #stmt;                        \
  } while (0)
