#include "net/dense.h"

#include "Eigen/Core"

namespace ponder {
namespace {

void EigenMatMul(const float* a, int m, int k, const float* b,
                 ptrdiff_t b_row_stride, ptrdiff_t b_col_stride, int n,
                 float* c) {
  Eigen::Map<Eigen::MatrixXf> product(c, m, n);
  const Eigen::Map<const Eigen::MatrixXf> lhs(a, m, k);
  if (b_row_stride == 1) {
    // Contiguous columns: for n == 1 Eigen's matrix-vector kernel reads them
    // in place.
    product.noalias() =
        lhs * Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>(
                  b, k, n, Eigen::OuterStride<>(b_col_stride));
  } else {
    using Strides = Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>;
    product.noalias() = lhs * Eigen::Map<const Eigen::MatrixXf, 0, Strides>(
                                  b, k, n, Strides(b_col_stride, b_row_stride));
  }
}

#if defined(__AVX512F__)
// 32 rows (two AVX-512 registers) by up to 8 columns of accumulators: 16 of
// the 32 registers, each A column loaded once per 8 output columns.
constexpr int kBlockRows = 32;
constexpr int kBlockCols = 8;

template <int kCols>
void Block(const float* a, int m, int k, const float* b, ptrdiff_t b_row_stride,
           ptrdiff_t b_col_stride, float* c, int row, int col) {
  using Column = Eigen::Matrix<float, kBlockRows, 1>;
  Eigen::Matrix<float, kBlockRows, kCols> accumulator;
  accumulator.setZero();
  for (int i = 0; i < k; ++i) {
    const Eigen::Map<const Column> a_column(a + row +
                                            static_cast<ptrdiff_t>(i) * m);
    const float* b_row = b + i * b_row_stride + col * b_col_stride;
    for (int j = 0; j < kCols; ++j) {
      accumulator.col(j) += a_column * b_row[j * b_col_stride];
    }
  }
  for (int j = 0; j < kCols; ++j) {
    Eigen::Map<Column>(c + row + static_cast<ptrdiff_t>(col + j) * m) =
        accumulator.col(j);
  }
}

void BlockedMatMul(const float* a, int m, int k, const float* b,
                   ptrdiff_t b_row_stride, ptrdiff_t b_col_stride, int n,
                   float* c) {
  for (int row = 0; row < m; row += kBlockRows) {
    int col = 0;
    for (; col + kBlockCols <= n; col += kBlockCols) {
      Block<kBlockCols>(a, m, k, b, b_row_stride, b_col_stride, c, row, col);
    }
    // The learner's last minibatch of a pass holds 16 to 31 samples: a tail
    // of up to 7 columns in at most three more sweeps over A, not seven.
    if (n - col >= 4) {
      Block<4>(a, m, k, b, b_row_stride, b_col_stride, c, row, col);
      col += 4;
    }
    if (n - col >= 2) {
      Block<2>(a, m, k, b, b_row_stride, b_col_stride, c, row, col);
      col += 2;
    }
    if (n - col >= 1) {
      Block<1>(a, m, k, b, b_row_stride, b_col_stride, c, row, col);
    }
  }
}
#endif

}  // namespace

void MatMul(const float* a, int m, int k, const float* b,
            ptrdiff_t b_row_stride, ptrdiff_t b_col_stride, int n, float* c) {
#if defined(__AVX512F__)
  // A single column is a matrix-vector product, where Eigen is already at
  // the memory bandwidth.
  if (m % kBlockRows == 0 && n > 1) {
    BlockedMatMul(a, m, k, b, b_row_stride, b_col_stride, n, c);
    return;
  }
#endif
  EigenMatMul(a, m, k, b, b_row_stride, b_col_stride, n, c);
}

}  // namespace ponder
