// NodeStore: the node array of a search tree that grows by many thousands of nodes in one plan
// and is emptied at the start of the next.
//
// Why not std::vector. A vector that outgrows its capacity moves every node into a buffer twice
// the size, whose fresh pages the kernel maps as they are first touched: in Ref-Basic on
// Random3D #4 (about 3,500 simulations of 40 primitive steps in 0.1 s, 131 k history nodes) the
// one simulation that crossed a power of two took 10-28 ms, past the plan's deadline
// (bench_deadline, bench/README.md). And emptying such a tree freed every node's own vectors at
// once, some 400 k blocks, after which one simulation early in the next plan took about 5 ms.
//
// Here nodes live in fixed-size chunks that never move, so growth costs one chunk at a time,
// and clear() keeps the nodes for the next plan: a kept node is emptied by its reset() when it
// is reused, which keeps its small buffers (a reused node allocates nothing) and returns large
// ones. Memory therefore stays what the largest tree so far needed.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace ropras3::planner::solvers {

template <class T, std::size_t kChunkNodes = 1024>
class NodeStore {
 public:
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return chunks_[i / kChunkNodes][i % kChunkNodes]; }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunkNodes][i % kChunkNodes]; }

  // Appends an empty node and returns it (a reference that stays valid until clear()).
  T& push() {
    if (size_ == chunks_.size() * kChunkNodes)
      chunks_.push_back(std::make_unique<T[]>(kChunkNodes));
    T& node = (*this)[size_++];
    node.reset();
    return node;
  }

  // Size 0; the nodes stay allocated, to be reset and reused by push().
  void clear() { size_ = 0; }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

// What a reused node of the tree solvers keeps, in elements: buffers this small are kept,
// larger ones returned. Most nodes of a deep tree hold one particle, one action and one child;
// the few near the root that hold thousands give theirs back.
inline constexpr std::size_t kKeepParticles = 8, kKeepEdges = 16, kKeepMoves = 64;

// Empties v, keeping its buffer if it holds at most `keep` elements and freeing it otherwise.
template <class V>
void empty_keeping_small(V& v, std::size_t keep) {
  if (v.capacity() > keep)
    V().swap(v);
  else
    v.clear();
}

}  // namespace ropras3::planner::solvers
