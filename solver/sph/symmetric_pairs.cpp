#include "solver/sph/symmetric_pairs.hpp"

#include <omp.h>

#include <algorithm>

namespace mesosph::sph {

void SymmetricPairs::assign(const PairList& forward, std::size_t particles) {
  const std::size_t n = particles;
  begin_.resize(n + 1);
  begin_[0] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& block = forward.block(k / PairList::kBlockSize);
    begin_[k + 1] =
        begin_[k] + static_cast<std::uint32_t>(block.neighbours(k % PairList::kBlockSize).size());
  }
  second_.resize(begin_[n]);
  const std::ptrdiff_t blocks = static_cast<std::ptrdiff_t>(forward.block_count());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * PairList::kBlockSize;
    const std::size_t last = std::min(first + PairList::kBlockSize, n);
    for (std::size_t k = first; k < last; ++k) {
      const auto seconds = forward.block(b).neighbours(k - first);
      std::copy(seconds.begin(), seconds.end(), second_.begin() + begin_[k]);
    }
  }

  // The transpose, a counting sort by the second particle. Each thread counts and then places
  // the slots of one contiguous range of first particles; the ranges' offsets follow each other
  // in thread order, so every particle's entries come by ascending first particle for any
  // number of threads.
  const int max_threads = omp_get_max_threads();
  counts_.assign(static_cast<std::size_t>(max_threads) * n, 0);
  transposed_begin_.resize(n + 1);
#pragma omp parallel num_threads(max_threads)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t k0 = n * t / threads, k1 = n * (t + 1) / threads;
    std::uint32_t* count = counts_.data() + t * n;
    for (std::size_t k = k0; k < k1; ++k)
      for (std::uint32_t s = begin_[k]; s < begin_[k + 1]; ++s) ++count[second_[s]];
#pragma omp barrier
#pragma omp single
    {
      std::uint32_t total = 0;
      for (std::size_t j = 0; j < n; ++j) {
        transposed_begin_[j] = total;
        for (std::size_t u = 0; u < threads; ++u) {
          std::uint32_t& c = counts_[u * n + j];
          const std::uint32_t here = c;
          c = total;  // from here on: where thread u places its next entry for j
          total += here;
        }
      }
      transposed_begin_[n] = total;
      transposed_first_.resize(total);
      transposed_slot_.resize(total);
    }
    for (std::size_t k = k0; k < k1; ++k)
      for (std::uint32_t s = begin_[k]; s < begin_[k + 1]; ++s) {
        const std::uint32_t e = count[second_[s]]++;
        transposed_first_[e] = static_cast<std::uint32_t>(k);
        transposed_slot_[e] = s;
      }
  }
}

}  // namespace mesosph::sph
