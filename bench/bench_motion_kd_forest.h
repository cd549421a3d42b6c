// KdTree<D>: nearest neighbours over the nodes of one RRT tree in 2 to 12 dimensions.
//
// RRT trees grow outwards, so inserting their nodes one by one into a single k-d tree builds
// long chains and queries degrade to linear scans. Instead the nodes live in a logarithmic
// forest (Bentley & Saxe): a small buffer scanned directly, and balanced static k-d trees of
// kBuffer * 2^i nodes; a full buffer is merged with the full levels below the first empty one
// and rebuilt there. Insertion is amortised O(log^2 n), a query visits O(log n) balanced trees.
// Points live in the caller's array (node i at pts + i * D); all storage is sized once by
// reserve(), so inserting and querying allocate nothing.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace ropras3::planner::motion {

template <int D>
class KdTree {
 public:
  static constexpr int kBuffer = 32;
  static constexpr int kLeaf = 8;

  void reserve(int capacity) {
    levels_.clear();
    for (std::size_t size = kBuffer; size / 2 < std::size_t(capacity) + kBuffer; size *= 2)
      levels_.push_back(Level{std::vector<int>(size), std::vector<std::uint8_t>(size), 0});
    scratch_.resize(std::size_t(capacity) + kBuffer);
    clear();
  }
  void clear() {
    size_ = 0;
    buffered_ = 0;
    for (Level& l : levels_) l.count = 0;
  }
  int size() const { return size_; }

  // Adds node size(), whose point is pts[size() * D ...].
  void insert(const double* pts) {
    buffer_[buffered_++] = size_++;
    if (buffered_ < kBuffer) return;
    // Gather the buffer and the full levels below the first empty one into that level.
    int n = 0;
    for (int i = 0; i < buffered_; ++i) scratch_[n++] = buffer_[i];
    buffered_ = 0;
    std::size_t k = 0;
    while (levels_[k].count > 0) {
      for (int i = 0; i < levels_[k].count; ++i) scratch_[n++] = levels_[k].index[i];
      levels_[k].count = 0;
      ++k;
    }
    Level& target = levels_[k];
    std::copy(scratch_.begin(), scratch_.begin() + n, target.index.begin());
    target.count = n;
    build(pts, target, 0, n);
  }

  // The index of the node nearest q (size() > 0); ties go to the first found.
  int nearest(const double* pts, const double* q) const {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < buffered_; ++i) visit(pts, q, buffer_[i], best, best_d2);
    for (const Level& l : levels_)
      if (l.count > 0) search(pts, l, 0, l.count, q, best, best_d2);
    return best;
  }

 private:
  // A balanced k-d tree stored implicitly: the node of range [lo, hi) is index[(lo + hi) / 2],
  // split along split[(lo + hi) / 2], its subtrees [lo, mid) and [mid + 1, hi).
  struct Level {
    std::vector<int> index;
    std::vector<std::uint8_t> split;
    int count;
  };

  static void visit(const double* pts, const double* q, int node, int& best, double& best_d2) {
    const double* p = pts + std::size_t(node) * D;
    double d2 = 0;
    for (int k = 0; k < D; ++k) d2 += (q[k] - p[k]) * (q[k] - p[k]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = node;
    }
  }

  void build(const double* pts, Level& l, int lo, int hi) {
    if (hi - lo <= kLeaf) return;
    // Split along the axis of widest spread, at the median.
    double lo_c[D], hi_c[D];
    for (int k = 0; k < D; ++k) {
      lo_c[k] = std::numeric_limits<double>::infinity();
      hi_c[k] = -lo_c[k];
    }
    for (int i = lo; i < hi; ++i)
      for (int k = 0; k < D; ++k) {
        const double v = pts[std::size_t(l.index[i]) * D + k];
        lo_c[k] = std::min(lo_c[k], v);
        hi_c[k] = std::max(hi_c[k], v);
      }
    int axis = 0;
    for (int k = 1; k < D; ++k)
      if (hi_c[k] - lo_c[k] > hi_c[axis] - lo_c[axis]) axis = k;
    const int mid = (lo + hi) / 2;
    std::nth_element(l.index.begin() + lo, l.index.begin() + mid, l.index.begin() + hi,
                     [&](int a, int b) {
                       return pts[std::size_t(a) * D + axis] < pts[std::size_t(b) * D + axis];
                     });
    l.split[mid] = std::uint8_t(axis);
    build(pts, l, lo, mid);
    build(pts, l, mid + 1, hi);
  }

  static void search(const double* pts, const Level& l, int lo, int hi, const double* q, int& best,
                     double& best_d2) {
    if (hi - lo <= kLeaf) {  // small subtrees: a plain scan beats descending
      for (int k = lo; k < hi; ++k) visit(pts, q, l.index[k], best, best_d2);
      return;
    }
    const int mid = (lo + hi) / 2;
    const int node = l.index[mid];
    visit(pts, q, node, best, best_d2);
    const int axis = l.split[mid];
    const double diff = q[axis] - pts[std::size_t(node) * D + axis];
    if (diff < 0) {
      search(pts, l, lo, mid, q, best, best_d2);
      if (diff * diff < best_d2) search(pts, l, mid + 1, hi, q, best, best_d2);
    } else {
      search(pts, l, mid + 1, hi, q, best, best_d2);
      if (diff * diff < best_d2) search(pts, l, lo, mid, q, best, best_d2);
    }
  }

  std::vector<Level> levels_;
  std::vector<int> scratch_;
  int buffer_[kBuffer];
  int buffered_ = 0;
  int size_ = 0;
};

}  // namespace ropras3::planner::motion
