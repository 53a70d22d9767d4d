#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "turmell/protocol/WireProtocol.h"

// Counts the error patterns of weight 3 to 5 in payload ‖ CRC-32C that the CRC does not detect,
// for a payload of `payloadBytes`. An error is undetected iff the XOR of its bits' syndromes is
// 0 (the syndrome of a payload bit: the CRC's linear part of that unit vector; of a CRC bit: the
// bit). Weight 3 and 5 show as a triple whose XOR equals a pair's; weight 4 as two equal pairs.
namespace turmell::protocol::test {

struct CrcMisses {
  std::size_t codewordBits = 0;
  std::size_t weight4 = 0;     // pairs with equal syndromes
  std::size_t weight3or5 = 0;  // triples equal to a pair (weight 3 if they share a bit)
};

inline CrcMisses undetectedErrors(std::size_t payloadBytes, bool includeWeight5) {
  std::vector<std::uint32_t> syn;
  std::vector<std::uint8_t> unit(payloadBytes, 0);
  for (std::size_t i = 0; i < payloadBytes * 8; ++i) {
    unit[i / 8] = static_cast<std::uint8_t>(1u << (i % 8));
    syn.push_back(crc32cUpdate(0, unit.data(), unit.size()));
    unit[i / 8] = 0;
  }
  for (int k = 0; k < 32; ++k) syn.push_back(1u << k);
  const std::size_t n = syn.size();
  CrcMisses m;
  m.codewordBits = n;

  // Open-addressing set of all pair syndromes.
  std::size_t cap = 1;
  while (cap < n * n) cap <<= 1;
  std::vector<std::uint32_t> key(cap, 0);
  std::vector<std::uint8_t> used(cap, 0);
  const auto slot = [&](std::uint32_t x) {
    return static_cast<std::size_t>((x * 2654435761u) ^ (x >> 15)) & (cap - 1);
  };
  const auto contains = [&](std::uint32_t s) {
    for (std::size_t p = slot(s); used[p]; p = (p + 1) & (cap - 1)) {
      if (key[p] == s) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::uint32_t s = syn[i] ^ syn[j];
      std::size_t p = slot(s);
      while (used[p] && key[p] != s) p = (p + 1) & (cap - 1);
      if (used[p]) {
        ++m.weight4;
      } else {
        used[p] = 1;
        key[p] = s;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (contains(syn[i])) ++m.weight3or5;  // weight 3
  }
  if (includeWeight5) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const std::uint32_t a = syn[i] ^ syn[j];
        for (std::size_t k = j + 1; k < n; ++k) {
          if (contains(a ^ syn[k])) ++m.weight3or5;
        }
      }
    }
  }
  return m;
}

}  // namespace turmell::protocol::test
