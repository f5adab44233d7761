#pragma once
// The material pairs of a neighbour search, each once. Particle k (the cell list's order) owns
// the slots of its candidates j > k, in the order the search found them, in one flat array;
// the transpose gives each particle the slots where it is the second, by ascending first
// particle. A pass writes each pair's term into its slot once (Eq. 5's pair terms are
// antisymmetric: grad_j W_ji = -grad_i W_ij), and each particle then sums its own slots and its
// transposed ones in this fixed order, so that the sums do not depend on the thread count.
#include <cstdint>
#include <vector>

#include "solver/sph/pair_list.hpp"

namespace mesosph::sph {

class SymmetricPairs {
 public:
  // Flattens `forward` (the candidates j > k of each of `particles` particles, filled by
  // particle) into slots and builds the transpose.
  void assign(const PairList& forward, std::size_t particles);

  std::size_t slot_count() const { return second_.size(); }

  // Slots [first_begin(k), first_begin(k + 1)) are the pairs (k, second(s)), second(s) > k.
  std::uint32_t first_begin(std::size_t k) const { return begin_[k]; }
  std::uint32_t second(std::uint32_t s) const { return second_[s]; }
  const std::uint32_t* seconds() const { return second_.data(); }

  // Entries [second_begin(k), second_begin(k + 1)) are the pairs (first(e), k), first(e) < k,
  // stored in slot slot(e), by ascending first(e).
  std::uint32_t second_begin(std::size_t k) const { return transposed_begin_[k]; }
  std::uint32_t first(std::uint32_t e) const { return transposed_first_[e]; }
  std::uint32_t slot(std::uint32_t e) const { return transposed_slot_[e]; }

 private:
  std::vector<std::uint32_t> begin_;             // particles + 1
  std::vector<std::uint32_t> second_;            // per slot
  std::vector<std::uint32_t> transposed_begin_;  // particles + 1
  std::vector<std::uint32_t> transposed_first_, transposed_slot_;
  std::vector<std::uint32_t> counts_;  // per thread and particle: scratch of the transpose
};

}  // namespace mesosph::sph
