"""std::mt19937 as the thesis code draws from it (design §13), compiled: a generator is a
uint64[625] array, the 624 words of its state and the index of the next one."""

import numpy as np

from core.compiled import compiled, inlined

N, M = 624, 397
MAX = 4294967295.0  # rng.max()
MAX_DRAW = np.uint64(4294967295)


def mt19937(seed: int) -> np.ndarray:
    """A generator seeded as ``std::mt19937(seed)`` (Matsumoto and Nishimura's init_genrand)."""
    state = np.zeros(N + 1, dtype=np.uint64)
    state[0] = seed & 0xFFFFFFFF
    for i in range(1, N):
        prev = int(state[i - 1])
        state[i] = (1812433253 * (prev ^ (prev >> 30)) + i) & 0xFFFFFFFF
    state[N] = N
    return state


@compiled
def _twist(mt):
    upper, lower, matrix = np.uint64(0x80000000), np.uint64(0x7FFFFFFF), np.uint64(0x9908B0DF)
    for i in range(N):
        y = (mt[i] & upper) | (mt[(i + 1) % N] & lower)
        mt[i] = mt[(i + M) % N] ^ (y >> np.uint64(1)) ^ (matrix if y & np.uint64(1) else np.uint64(0))


@inlined
def draw(mt):
    """The next 32-bit draw, ``rng()``."""
    if mt[N] >= N:
        _twist(mt)
        mt[N] = 0
    y = mt[mt[N]]
    mt[N] += np.uint64(1)
    y ^= y >> np.uint64(11)
    y ^= (y << np.uint64(7)) & np.uint64(0x9D2C5680)
    y ^= (y << np.uint64(15)) & np.uint64(0xEFC60000)
    y ^= y >> np.uint64(18)
    return y


@inlined
def fraction(mt):
    """``(double)rng() / rng.max()``: the closed interval [0, 1]."""
    return float(draw(mt)) / MAX


@inlined
def uniform(mt, a, b):
    """``std::uniform_real_distribution<double>(a, b)(rng)`` of libstdc++ (generate_canonical
    from two draws)."""
    r0 = float(draw(mt))
    r1 = float(draw(mt))
    canonical = (r0 + r1 * 4294967296.0) / 18446744073709551616.0
    if canonical >= 1.0:
        canonical = np.nextafter(1.0, 0.0)
    return a + (b - a) * canonical
