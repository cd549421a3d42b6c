// KdTree<D>: an incremental k-d tree over the nodes of one RRT tree, for nearest-neighbour
// queries in 2 to 12 dimensions. Points live in the caller's array (node i at pts + i * D);
// the tree keeps only child links and an explicit query stack, all sized once by reserve(),
// so inserting and querying allocate nothing.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace ropras3::planner::motion {

template <int D>
class KdTree {
 public:
  void reserve(int capacity) {
    left_.assign(capacity, -1);
    right_.assign(capacity, -1);
    split_.assign(capacity, 0);
    stack_.resize(std::size_t(capacity) + 1);
  }
  void clear() { size_ = 0; }
  int size() const { return size_; }

  // Adds node `size()`, whose point is pts[size() * D ...].
  void insert(const double* pts) {
    const int id = size_++;
    left_[id] = right_[id] = -1;
    if (id == 0) {
      split_[0] = 0;
      return;
    }
    const double* p = pts + std::size_t(id) * D;
    int node = 0;
    for (;;) {
      const int s = split_[node];
      int& child = p[s] < pts[std::size_t(node) * D + s] ? left_[node] : right_[node];
      if (child < 0) {
        child = id;
        split_[id] = std::uint8_t((s + 1) % D);
        return;
      }
      node = child;
    }
  }

  // The index of the node nearest q (size() > 0).
  int nearest(const double* pts, const double* q) const {
    int best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    StackEntry* stack = stack_.data();
    int top = 0;
    stack[top++] = {0, 0.0};
    while (top > 0) {
      const StackEntry e = stack[--top];
      if (e.bound >= best_d2) continue;
      const double* p = pts + std::size_t(e.node) * D;
      double d2 = 0;
      for (int i = 0; i < D; ++i) d2 += (q[i] - p[i]) * (q[i] - p[i]);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = e.node;
      }
      const int s = split_[e.node];
      const double diff = q[s] - p[s];
      const int near = diff < 0 ? left_[e.node] : right_[e.node];
      const int far = diff < 0 ? right_[e.node] : left_[e.node];
      // The far side first onto the stack, so the near side is searched first.
      if (far >= 0 && diff * diff < best_d2) stack[top++] = {far, diff * diff};
      if (near >= 0) stack[top++] = {near, 0.0};
    }
    return best;
  }

 private:
  // A subtree root and a lower bound on its squared distance to the query. Every node is
  // pushed at most once per query, so capacity + 1 entries suffice.
  struct StackEntry {
    int node;
    double bound;
  };
  std::vector<int> left_, right_;
  std::vector<std::uint8_t> split_;
  mutable std::vector<StackEntry> stack_;
  int size_ = 0;
};

}  // namespace ropras3::planner::motion
