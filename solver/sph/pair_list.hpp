#pragma once
// Pairs found by one scan of a cell list, kept for a later pass over the same positions: for each
// particle its neighbours and one number per pair (a kernel value or derivative). Particles are
// grouped in blocks of consecutive indices so that threads fill the blocks independently; the
// content does not depend on which thread filled which block.
#include <cstdint>
#include <span>
#include <vector>

namespace mesosph::sph {

class PairList {
 public:
  static constexpr std::size_t kBlockSize = 256;

  class Block {
   public:
    void clear() {
      neighbour_.clear();
      weight_.clear();
      end_.clear();
    }
    void add(std::uint32_t j, double weight) {
      neighbour_.push_back(j);
      weight_.push_back(weight);
    }
    // Ends the pairs of the current particle; the next add() starts the following one.
    void close_particle() { end_.push_back(static_cast<std::uint32_t>(neighbour_.size())); }

    // Calls visit(j, weight) for the pairs of the block's `local`-th particle, in insertion order.
    template <class Visitor>
    void for_each(std::size_t local, Visitor&& visit) const {
      const std::uint32_t begin = local == 0 ? 0 : end_[local - 1];
      for (std::uint32_t q = begin; q < end_[local]; ++q) visit(neighbour_[q], weight_[q]);
    }

    // The neighbours of the block's `local`-th particle, in insertion order.
    std::span<const std::uint32_t> neighbours(std::size_t local) const {
      const std::uint32_t begin = local == 0 ? 0 : end_[local - 1];
      return {neighbour_.data() + begin, end_[local] - begin};
    }

   private:
    std::vector<std::uint32_t> neighbour_;
    std::vector<double> weight_;
    std::vector<std::uint32_t> end_;  // one past the last pair of each particle
  };

  void resize(std::size_t particles) { blocks_.resize((particles + kBlockSize - 1) / kBlockSize); }
  std::size_t block_count() const { return blocks_.size(); }
  Block& block(std::size_t b) { return blocks_[b]; }
  const Block& block(std::size_t b) const { return blocks_[b]; }

 private:
  std::vector<Block> blocks_;
};

}  // namespace mesosph::sph
