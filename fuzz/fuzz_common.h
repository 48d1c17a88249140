#pragma once
// Shared by the libFuzzer targets of fuzz/ (see fuzz/README.md). Each target feeds the bytes
// to one reader or stage; lineseg::Error is the expected answer to bad input and is
// swallowed. Anything else escaping (another exception type, a sanitizer report, a crash, a
// timeout) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace lineseg::fuzz {

inline std::string Text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs f(); bad input (lineseg::Error) is fine, anything else propagates to libFuzzer.
template <typename F>
void ExpectingOnlyErrors(F f) {
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace lineseg::fuzz
