// The matrix products of dense layers, for the forward pass and backprop.
//
// Column-major throughout:
//   // y (outputs x batch) = W (outputs x inputs) * x (inputs x batch)
//   MatMul(w, outputs, inputs, x, /*b_row_stride=*/1, /*b_col_stride=*/inputs,
//          batch, y);
// On AVX-512 builds, products whose row count is a multiple of 32 and that
// have several columns go through a register-blocked kernel (about twice
// Eigen's speed for the paper's 256 x 256 x 16); everything else through
// Eigen's general product. Results depend only on the shapes and the build.
#ifndef PONDER_NET_DENSE_H_
#define PONDER_NET_DENSE_H_

#include <cstddef>

namespace ponder {

// c (m x n) = a (m x k) * B with B(i, j) = b[i * b_row_stride + j *
// b_col_stride], so B can be a matrix or a transposed one. `c` must not
// overlap the inputs.
void MatMul(const float* a, int m, int k, const float* b,
            ptrdiff_t b_row_stride, ptrdiff_t b_col_stride, int n, float* c);

}  // namespace ponder

#endif  // PONDER_NET_DENSE_H_
