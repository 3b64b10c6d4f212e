#include "net/dense.h"

#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace ponder {
namespace {

// Shapes on both sides of the blocked kernel's conditions (rows a multiple
// of 32, more than one column, column tails), B plain and transposed.
TEST(MatMulTest, MatchesADoubleReference) {
  struct Shape {
    int m, k, n;
  };
  const Shape shapes[] = {{64, 5, 13},  {32, 16, 8}, {256, 4, 16}, {64, 7, 1},
                          {3, 256, 16}, {10, 9, 2},  {32, 3, 23},  {64, 2, 6}};
  std::mt19937_64 rng(1);
  std::normal_distribution<float> normal;
  for (const Shape& s : shapes) {
    for (const bool transposed : {false, true}) {
      std::vector<float> a(s.m * s.k), b(s.k * s.n), c(s.m * s.n);
      for (float& x : a) x = normal(rng);
      for (float& x : b) x = normal(rng);
      // B(i, j) lives at b[i + j * k] (plain) or b[i * n + j] (the
      // transpose of an n x k matrix).
      const ptrdiff_t row_stride = transposed ? s.n : 1;
      const ptrdiff_t col_stride = transposed ? 1 : s.k;
      MatMul(a.data(), s.m, s.k, b.data(), row_stride, col_stride, s.n,
             c.data());
      for (int i = 0; i < s.m; ++i) {
        for (int j = 0; j < s.n; ++j) {
          double expected = 0.0;
          for (int l = 0; l < s.k; ++l) {
            expected += static_cast<double>(a[i + l * s.m]) *
                        b[l * row_stride + j * col_stride];
          }
          ASSERT_NEAR(c[i + j * s.m], expected, 1e-4 * (1 + std::abs(expected)))
              << s.m << "x" << s.k << "x" << s.n << " transposed " << transposed
              << " at " << i << "," << j;
        }
      }
    }
  }
}

}  // namespace
}  // namespace ponder
