#pragma once
// A map from 64-bit keys to int values with open addressing (linear probing, power-of-two
// capacity, grown at half full): the only operation is Emplace, which inserts a key or
// finds it. The stage-6 steps map grid points and vertex pairs to ids with it; it does what
// std::unordered_map<uint64_t, int>::emplace did there without a node allocation per key.
// Iteration order is not offered, so nothing can depend on it.

#include <cstdint>
#include <utility>
#include <vector>

namespace lineseg {

class FlatHashMap {
 public:
  explicit FlatHashMap(size_t expected = 0) { Reserve(expected); }

  // Room for n keys without growing.
  void Reserve(size_t n) {
    size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    if (capacity > slots_.size()) Rehash(capacity);
  }

  // Inserts (key, value) unless the key is present. Returns the key's value and whether it
  // was inserted.
  std::pair<int, bool> Emplace(uint64_t key, int value) {
    if (2 * (size_ + 1) > slots_.size()) Rehash(2 * slots_.size());
    size_t i = Index(key);
    while (slots_[i].used) {
      if (slots_[i].key == key) return {slots_[i].value, false};
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = {key, value, true};
    ++size_;
    return {value, true};
  }

  size_t Size() const { return size_; }

 private:
  struct Slot {
    uint64_t key = 0;
    int value = 0;
    bool used = false;
  };

  size_t Index(uint64_t key) const {
    // Fibonacci hashing: the high bits of key * 2^64 / phi.
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }

  void Rehash(size_t capacity) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{});
    shift_ = 64;
    for (size_t c = capacity; c > 1; c /= 2) --shift_;
    size_ = 0;
    for (const Slot& s : old) {
      if (s.used) Emplace(s.key, s.value);
    }
  }

  std::vector<Slot> slots_;
  int shift_ = 64;
  size_t size_ = 0;
};

}  // namespace lineseg
