#pragma once
// Union-find over 0..n-1 with path halving. The root of a set is its smallest element, so
// for pixels indexed in raster order a set's root is its first pixel (deterministic
// numbering of regions).

#include <numeric>
#include <vector>

namespace lineseg {

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  int Find(int i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }

  // Joins the sets of a and b; returns the root of the joined set.
  int Unite(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
    return a < b ? a : b;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace lineseg
