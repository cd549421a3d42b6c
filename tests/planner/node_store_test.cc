#include "planner/solvers/node_store.h"

#include <gtest/gtest.h>

#include <vector>

namespace ropras3::planner::solvers {
namespace {

struct Node {
  int value = 0;
  std::vector<int> items;
  void reset() {
    value = 0;
    empty_keeping_small(items, 4);
  }
};

// A tree holds references to its nodes while it grows (a parent while its child is added):
// growth must never move a node, as a vector's reallocation would.
TEST(NodeStore, NodesStayWhereTheyAreWhileTheStoreGrows) {
  NodeStore<Node, 64> store;
  Node& first = store.push();
  first.value = 7;
  const Node* where = &first;
  for (int i = 1; i < 10'000; ++i) store.push().value = i;
  ASSERT_EQ(store.size(), 10'000u);
  EXPECT_EQ(&store[0], where);
  EXPECT_EQ(store[0].value, 7);
  for (std::size_t i = 1; i < store.size(); ++i) ASSERT_EQ(store[i].value, int(i));
}

// After clear() the next plan's nodes are the old ones, emptied: nothing of the earlier tree
// shows, small buffers are reused as they are, and large ones are given back.
TEST(NodeStore, ReusedNodesAreEmptyKeepSmallBuffersAndReturnLargeOnes) {
  NodeStore<Node, 8> store;
  Node& small = store.push();
  small.value = 3;
  small.items = {1, 2, 3};
  const int* small_buffer = small.items.data();
  Node& large = store.push();
  large.items.assign(1000, 5);
  store.clear();
  EXPECT_EQ(store.size(), 0u);

  Node& again = store.push();
  EXPECT_EQ(&again, &small);
  EXPECT_EQ(again.value, 0);
  EXPECT_TRUE(again.items.empty());
  EXPECT_EQ(again.items.data(), small_buffer) << "a small buffer is kept for reuse";
  Node& again_large = store.push();
  EXPECT_TRUE(again_large.items.empty());
  EXPECT_EQ(again_large.items.capacity(), 0u) << "a large buffer is returned";
}

}  // namespace
}  // namespace ropras3::planner::solvers
