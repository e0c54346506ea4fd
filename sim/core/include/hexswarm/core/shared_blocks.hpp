#pragma once
// A fixed-length array stored as blocks of K items that copies of the array share (copy on write):
// copying the array copies one pointer per block, and writing into a block that another copy still holds
// copies that block alone first. A network that splits copies its belief, and the parts then differ only
// where their robots learn something new; a merge of two such parts compares only the blocks they no
// longer share.
//
// Not for sharing between threads: a block's use count decides whether a write may go in place.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace hexswarm {

template <class T, std::size_t K>
class SharedBlocks {
 public:
  using Block = std::array<T, K>;

  // n value-initialised items, all blocks one shared block until written to.
  explicit SharedBlocks(std::size_t n) : size_(n), blocks_((n + K - 1) / K, std::make_shared<Block>()) {}

  std::size_t size() const { return size_; }
  std::size_t block_count() const { return blocks_.size(); }
  const T& operator[](std::size_t i) const { return (*blocks_[i / K])[i % K]; }
  const Block& block(std::size_t j) const { return *blocks_[j]; }

  T& writable(std::size_t i) { return writable_block(i / K)[i % K]; }
  Block& writable_block(std::size_t j) {
    std::shared_ptr<Block>& p = blocks_[j];
    if (p.use_count() > 1) p = std::make_shared<Block>(*p);
    return *p;
  }

  // Whether block j is the very block `other` holds (then their items are equal).
  bool shares_block(std::size_t j, const SharedBlocks& other) const { return blocks_[j] == other.blocks_[j]; }
  // Takes other's block j in place of this one's: for when their items are equal, so that they share it
  // again.
  void share_block(std::size_t j, const SharedBlocks& other) { blocks_[j] = other.blocks_[j]; }

 private:
  std::size_t size_;
  std::vector<std::shared_ptr<Block>> blocks_;
};

}  // namespace hexswarm
