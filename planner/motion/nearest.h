// NearestNeighbors<D>: the nearest node of one growing RRT tree, in 2 to 12 dimensions.
//
// RRT-Connect asks one nearest-neighbour query per iteration of trees that grow from one node to
// a few thousand, so the structure is made for small, growing sets (after VAMP's): the keys are
// float copies of the nodes in blocks of one SIMD vector of floats (8 on AVX2, 16 on AVX-512)
// per coordinate, and a query is a linear SIMD scan of them. Past kTreeFrom nodes (2-D and 3-D
// only: in 12-D a scan beats any tree at these sizes) the nodes move into a bucketed k-d tree
// whose leaves are such blocks; a full leaf splits at its median along its widest axis, so
// the tree adapts to the outward growth of RRT trees without rebuilding.
//
// Float keys make the answer the nearest node up to float rounding of the distances (a
// relative 1e-6): for a planner's nearest neighbour that is as good as exact. All storage is
// sized once by reserve(), so inserting and querying allocate nothing; memory never written
// (the capacity a tree does not reach) is never touched.
#pragma once

#include <algorithm>
#include <cstddef>
#include <experimental/simd>
#include <limits>
#include <memory>
#include <new>

namespace ropras3::planner::motion {

template <int D>
class NearestNeighbors {
 public:
  using FLanes = std::experimental::native_simd<float>;
  static constexpr int kW = int(FLanes::size());
  // Nodes from which 2-D and 3-D trees switch to the k-d tree (0: never); measured in
  // bench_motion_nn (a linear scan of 4,096 float keys costs about what a k-d query does).
  static constexpr int kTreeFrom = D <= 3 ? 4096 : 0;
  static constexpr int kLeafBlocks = 8;  // a leaf holds up to kLeafBlocks * kW nodes
  // Blocks from which a scan runs four chains of minima (bench_motion_nn, 2-D and 3-D).
  static constexpr int kChainsFrom = 16;
  static constexpr int kLeafCap = kLeafBlocks * kW;

  // Sizes the storage for `capacity` nodes and clears.
  void reserve(int capacity) {
    capacity_ = std::max(capacity, 1);
    const int linear = kTreeFrom > 0 ? std::min(capacity_, kTreeFrom) : capacity_;
    linear_.reset(blocks_for(linear) * D * kW);
    if (kTreeFrom > 0 && capacity_ > kTreeFrom) {
      // Every leaf holds at least kLeafCap / 4 nodes (built at most half full from halved
      // ranges, split when full into halves), so 4n / kLeafCap leaves suffice.
      max_leaves_ = 4 * capacity_ / kLeafCap + 4;
      leaf_keys_.reset(std::size_t(max_leaves_) * kLeafBlocks * D * kW);
      leaf_ids_.reset(std::size_t(max_leaves_) * kLeafCap);
      leaf_count_.reset(std::size_t(max_leaves_));
      nodes_.reset(std::size_t(max_leaves_));
      scratch_.reset(std::size_t(capacity_));
    }
    clear();
  }
  void clear() {
    size_ = 0;
    leaves_ = 0;
    node_count_ = 0;
    root_ = kNoTree;
  }
  int size() const { return size_; }
  bool uses_tree() const { return root_ != kNoTree; }

  // Adds node size(), whose point is pts[size() * D ...] (the caller's array of all nodes).
  // Fails silently past the reserved capacity (callers cap their trees below it).
  void insert(const double* pts) {
    if (size_ >= capacity_) return;
    const double* p = pts + std::size_t(size_) * D;
    const int id = size_++;
    if (root_ == kNoTree) {
      float* block = &linear_[std::size_t(id / kW) * D * kW];
      if (id % kW == 0) std::fill(block, block + D * kW, kFar);
      for (int k = 0; k < D; ++k) block[k * kW + id % kW] = float(p[k]);
      if (kTreeFrom > 0 && size_ == kTreeFrom && capacity_ > kTreeFrom) build(pts);
      return;
    }
    float key[D];
    for (int k = 0; k < D; ++k) key[k] = float(p[k]);
    int* link = &root_;
    while (*link >= 0) {
      const Node& n = nodes_[*link];
      link = &nodes_[*link].child[key[n.axis] >= n.split ? 1 : 0];
    }
    const int leaf = ~*link;
    if (leaf_count_[leaf] == kLeafCap) {
      *link = split(leaf);
      const Node& n = nodes_[*link];
      append(~n.child[key[n.axis] >= n.split ? 1 : 0], key, id);
      return;
    }
    append(leaf, key, id);
  }

  // The index of the node nearest q (size() > 0).
  int nearest(const double* /*pts*/, const double* q) const {
    float qf[D];
    for (int k = 0; k < D; ++k) qf[k] = float(q[k]);
    Best best;
    if (root_ == kNoTree)
      scan(&linear_[0], nullptr, size_, qf, best);
    else {
      float off[D] = {};
      search(root_, qf, best, off, 0.0f);
    }
    return best.id;
  }

 private:
  static constexpr int kNoTree = std::numeric_limits<int>::min();
  // Padding lanes: far enough that they never win, near enough that squares stay finite.
  static constexpr float kFar = 1e18f;

  // A buffer of T aligned for vector loads, left uninitialised (pages untouched until used).
  template <class T>
  struct Buffer {
    struct Free {
      void operator()(T* p) const { ::operator delete[](p, std::align_val_t(64)); }
    };
    std::unique_ptr<T[], Free> p;
    void reset(std::size_t n) {
      p.reset(static_cast<T*>(
          ::operator new[](std::max<std::size_t>(n, 1) * sizeof(T), std::align_val_t(64))));
    }
    T& operator[](std::size_t i) const { return p[i]; }
  };

  // An inner node: child[0] holds keys <= split along axis, child[1] keys >= split; a child
  // c < 0 is leaf ~c.
  struct Node {
    float split;
    int axis;
    int child[2];
  };
  struct Best {
    float d2 = std::numeric_limits<float>::infinity();
    int id = -1;
  };

  static std::size_t blocks_for(int n) { return std::size_t((n + kW - 1) / kW); }

  // One block's distances to q, kept in (best_d, best_b) where closer: per lane the least
  // distance so far and the block that first held it.
  [[gnu::always_inline]] static void scan_block(const float* keys, int b, const float* q,
                                                FLanes& best_d, FLanes& best_b) {
    namespace stdx = std::experimental;
    const float* blk = keys + std::size_t(b) * D * kW;
    FLanes d2(0.0f);
    for (int k = 0; k < D; ++k) {
      const FLanes diff = FLanes(blk + k * kW, stdx::vector_aligned) - q[k];
      d2 += diff * diff;
    }
    const auto closer = d2 < best_d;
    stdx::where(closer, best_d) = d2;
    stdx::where(closer, best_b) = float(b);
  }

  // Merges the minima (d, b) into (best_d, best_b), ties to the earlier block.
  [[gnu::always_inline]] static void merge(const FLanes& d, const FLanes& b, FLanes& best_d,
                                           FLanes& best_b) {
    namespace stdx = std::experimental;
    const auto take = d < best_d || (d == best_d && b < best_b);
    stdx::where(take, best_d) = d;
    stdx::where(take, best_b) = b;
  }

  // The nearest of n keys in blocks at `keys` (node ids `ids`, or the position when null).
  // In 2-D and 3-D, from kChainsFrom blocks on, four running minima, one per block modulo 4,
  // so that a block's compare-and-blend does not wait for the block before's (in one chain
  // that wait was the scan's cost); merged at the end with ties to the earlier block, they
  // answer what one running minimum over the blocks in order answers: per lane the first block
  // holding the lane's minimum, then the first such lane. Fewer blocks, or more dimensions
  // (whose sums, not the chain, bound the scan), take the one chain: the merges would cost more.
  static void scan(const float* keys, const int* ids, int n, const float* q, Best& best) {
    namespace stdx = std::experimental;
    const FLanes inf(std::numeric_limits<float>::infinity());
    FLanes d0 = inf, d1 = inf, d2 = inf, d3 = inf;
    FLanes b0(0.0f), b1(0.0f), b2(0.0f), b3(0.0f);
    const int blocks = int(blocks_for(n));
    if (D > 3 || blocks < kChainsFrom) {
      for (int b = 0; b < blocks; ++b) scan_block(keys, b, q, d0, b0);
      keep(d0, b0, ids, best);
      return;
    }
    int b = 0;
    for (; b + 4 <= blocks; b += 4) {
      scan_block(keys, b, q, d0, b0);
      scan_block(keys, b + 1, q, d1, b1);
      scan_block(keys, b + 2, q, d2, b2);
      scan_block(keys, b + 3, q, d3, b3);
    }
    if (b < blocks) scan_block(keys, b, q, d0, b0);
    if (b + 1 < blocks) scan_block(keys, b + 1, q, d1, b1);
    if (b + 2 < blocks) scan_block(keys, b + 2, q, d2, b2);
    merge(d1, b1, d0, b0);
    merge(d2, b2, d0, b0);
    merge(d3, b3, d0, b0);
    keep(d0, b0, ids, best);
  }
  // Keeps in best the first lane holding the least of best_d, if less than best's.
  [[gnu::always_inline]] static void keep(const FLanes& best_d, const FLanes& best_b,
                                          const int* ids, Best& best) {
    namespace stdx = std::experimental;
    const float m = stdx::hmin(best_d);
    if (!(m < best.d2)) return;
    // The first lane holding the minimum, as a mask's lowest bit (not a lane-by-lane search).
    const int l = stdx::find_first_set(best_d == m);
    const int pos = int(best_b[l]) * kW + l;
    best.d2 = m;
    best.id = ids ? ids[pos] : pos;
  }

  // Depth first, nearer child first; a farther child is skipped when the distance from q to
  // its cell, bounded by the offsets along the axes split on the way down (rd, the incremental
  // distance of Arya and Mount), is no less than the best found.
  void search(int node, const float* q, Best& best, float* off, float rd) const {
    if (node < 0) {
      const int leaf = ~node;
      scan(&leaf_keys_[std::size_t(leaf) * kLeafBlocks * D * kW],
           &leaf_ids_[std::size_t(leaf) * kLeafCap], leaf_count_[leaf], q, best);
      return;
    }
    const Node& n = nodes_[node];
    const float diff = q[n.axis] - n.split;
    const int near = diff >= 0 ? 1 : 0;
    search(n.child[near], q, best, off, rd);
    const float old = off[n.axis];
    const float far_rd = rd - old * old + diff * diff;
    if (far_rd < best.d2) {
      off[n.axis] = diff;
      search(n.child[1 - near], q, best, off, far_rd);
      off[n.axis] = old;
    }
  }

  float* leaf_block(int leaf, int slot) const {
    return &leaf_keys_[(std::size_t(leaf) * kLeafBlocks + std::size_t(slot / kW)) * D * kW];
  }
  int new_leaf() {
    const int leaf = leaves_++;
    leaf_count_[leaf] = 0;
    return leaf;
  }
  void append(int leaf, const float* key, int id) {
    const int slot = leaf_count_[leaf]++;
    float* block = leaf_block(leaf, slot);
    if (slot % kW == 0) std::fill(block, block + D * kW, kFar);
    for (int k = 0; k < D; ++k) block[k * kW + slot % kW] = key[k];
    leaf_ids_[std::size_t(leaf) * kLeafCap + slot] = id;
  }
  float key_of(int id, int axis, const double* pts) const {
    return float(pts[std::size_t(id) * D + axis]);
  }

  // Builds the tree over the kTreeFrom nodes so far, leaves at most half full.
  void build(const double* pts) {
    for (int i = 0; i < size_; ++i) scratch_[i] = i;
    root_ = build_range(pts, 0, size_);
  }
  int build_range(const double* pts, int lo, int hi) {
    if (hi - lo <= kLeafCap / 2) {
      const int leaf = new_leaf();
      for (int i = lo; i < hi; ++i) {
        float key[D];
        for (int k = 0; k < D; ++k) key[k] = key_of(scratch_[i], k, pts);
        append(leaf, key, scratch_[i]);
      }
      return ~leaf;
    }
    const int axis = widest_axis(pts, &scratch_[0] + lo, hi - lo);
    const int mid = (lo + hi) / 2;
    int* base = &scratch_[0];
    std::nth_element(base + lo, base + mid, base + hi,
                     [&](int a, int b) { return key_of(a, axis, pts) < key_of(b, axis, pts); });
    const int node = node_count_++;
    nodes_[node].axis = axis;
    nodes_[node].split = key_of(base[mid], axis, pts);
    const int left = build_range(pts, lo, mid);
    const int right = build_range(pts, mid, hi);
    nodes_[node].child[0] = left;
    nodes_[node].child[1] = right;
    return node;
  }
  int widest_axis(const double* pts, const int* ids, int n) const {
    int axis = 0;
    float widest = -1;
    for (int k = 0; k < D; ++k) {
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      for (int i = 0; i < n; ++i) {
        lo = std::min(lo, key_of(ids[i], k, pts));
        hi = std::max(hi, key_of(ids[i], k, pts));
      }
      if (hi - lo > widest) {
        widest = hi - lo;
        axis = k;
      }
    }
    return axis;
  }

  // Splits a full leaf at its median along its widest axis; returns the new inner node. The
  // leaf's keys are read back from its blocks (they are the nodes' float keys).
  int split(int leaf) {
    float keys[kLeafCap][D];
    int ids[kLeafCap];
    for (int i = 0; i < kLeafCap; ++i) {
      const float* block = leaf_block(leaf, i);
      for (int k = 0; k < D; ++k) keys[i][k] = block[k * kW + i % kW];
      ids[i] = leaf_ids_[std::size_t(leaf) * kLeafCap + i];
    }
    int axis = 0;
    float widest = -1;
    for (int k = 0; k < D; ++k) {
      float lo = keys[0][k], hi = keys[0][k];
      for (int i = 1; i < kLeafCap; ++i) {
        lo = std::min(lo, keys[i][k]);
        hi = std::max(hi, keys[i][k]);
      }
      if (hi - lo > widest) {
        widest = hi - lo;
        axis = k;
      }
    }
    int order[kLeafCap];
    for (int i = 0; i < kLeafCap; ++i) order[i] = i;
    const int mid = kLeafCap / 2;
    std::nth_element(order, order + mid, order + kLeafCap,
                     [&](int a, int b) { return keys[a][axis] < keys[b][axis]; });
    const int right = new_leaf();
    leaf_count_[leaf] = 0;
    for (int i = 0; i < kLeafCap; ++i)
      append(i < mid ? leaf : right, keys[order[i]], ids[order[i]]);
    const int node = node_count_++;
    nodes_[node] = Node{keys[order[mid]][axis], axis, {~leaf, ~right}};
    return node;
  }
  int capacity_ = 1;
  int size_ = 0;
  int root_ = kNoTree;
  int leaves_ = 0, max_leaves_ = 0, node_count_ = 0;
  Buffer<float> linear_;
  Buffer<float> leaf_keys_;
  Buffer<int> leaf_ids_;
  Buffer<int> leaf_count_;
  Buffer<Node> nodes_;
  Buffer<int> scratch_;
};

}  // namespace ropras3::planner::motion
