#pragma once

#include <cstdlib>

// How many trials, seeds or sessions a statistical test runs: CI runs a small count, and the
// documented longer study (docs/*.md) is the same test with an environment variable set.
namespace turmell::test {

// The positive whole number in environment variable `name`, else `fallback` (unset, empty, not
// a number or not positive).
inline int studySize(const char* name, int fallback) {
  if (const char* v = std::getenv(name)) {
    const int n = std::atoi(v);
    if (n > 0) return n;
  }
  return fallback;
}

}  // namespace turmell::test
