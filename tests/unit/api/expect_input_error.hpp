// Test helper: run a statement and check the api::InputError it throws, field by field.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "swingfree/api/input_error.hpp"

// Fails unless `statement` throws an InputError with exactly this code and path, and a message
// containing `message_part`.
#define EXPECT_INPUT_ERROR(statement, expected_code, expected_path, message_part)         \
  do {                                                                                    \
    try {                                                                                 \
      statement;                                                                          \
      ADD_FAILURE() << "no InputError from " #statement;                                  \
    } catch (const swingfree::api::InputError& e) {                                       \
      EXPECT_EQ(e.code, expected_code) << e.what();                                       \
      EXPECT_EQ(e.path, expected_path) << e.what();                                       \
      EXPECT_NE(e.message.find(message_part), std::string::npos)                          \
          << "message: " << e.message << "\nexpected to contain: " << (message_part);     \
    }                                                                                     \
  } while (false)
