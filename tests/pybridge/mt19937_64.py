"""std::mt19937_64 and Ponder's conversion of its draws to doubles
(envs/seeding.h), in pure Python, so that a Python environment can start
its episodes from a seed exactly as Ponder's built-in ones do.

  rng = Mt19937_64(seed)
  x = rng.uniform(-0.05, 0.05)  # UniformDouble(&rng, -0.05, 0.05)
"""

_MASK = (1 << 64) - 1
_N, _M = 312, 156
_UPPER, _LOWER = 0xFFFFFFFF80000000, 0x7FFFFFFF
_MATRIX = 0xB5026F5AA96619E9


class Mt19937_64:
    def __init__(self, seed):
        state = [seed & _MASK]
        for i in range(1, _N):
            previous = state[-1]
            state.append((6364136223846793005 * (previous ^ (previous >> 62))
                          + i) & _MASK)
        self._state = state
        self._index = _N

    def _twist(self):
        state = self._state
        for i in range(_N):
            y = (state[i] & _UPPER) | (state[(i + 1) % _N] & _LOWER)
            state[i] = state[(i + _M) % _N] ^ (y >> 1) ^ (_MATRIX if y & 1
                                                          else 0)
        self._index = 0

    def next(self):
        """The next 64-bit draw, as std::mt19937_64's operator()."""
        if self._index >= _N:
            self._twist()
        y = self._state[self._index]
        self._index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y

    def uniform01(self):
        """Uniform in [0, 1) with 53 random bits (Uniform01)."""
        return (self.next() >> 11) * 2.0**-53

    def uniform(self, low, high):
        """Uniform in [low, high) (UniformDouble)."""
        return low + (high - low) * self.uniform01()
