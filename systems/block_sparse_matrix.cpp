#include "systems/block_sparse_matrix.hpp"

#include "core/parallel.hpp"

namespace plume {
namespace {

// A cloth's block row is a dozen blocks (~0.1 us): 512 rows a task, so a 64 x 64 cloth
// splits eight ways and a few hundred rows run on the calling thread.
constexpr std::size_t kRowGrain = 512;

}  // namespace

void BlockSparseMatrix::multiply(const double* x, double* y) const {
  parallel_blocks(rows(), kRowGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) Eigen::Map<Eigen::Vector3d>(y + 3 * i) = row_times(i, x);
  });
}

}  // namespace plume
