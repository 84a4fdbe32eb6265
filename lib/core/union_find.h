#pragma once
// Disjoint sets over 0..n-1 (union-find with path halving) whose root is
// always the smallest member, so that sets listed by root come out in the
// order of their first member: the deterministic order the topology stages
// rely on (merged clusters, graph components, Kruskal repairs).

#include <cstddef>
#include <numeric>
#include <vector>

namespace ts {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t size() const { return parent_.size(); }
  // The root (smallest member) of x's set.
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  // Joins the sets of a and b; false when they were one set already.
  bool unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b)
      parent_[b] = a;
    else
      parent_[a] = b;
    return true;
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace ts
