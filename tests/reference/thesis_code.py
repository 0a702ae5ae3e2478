"""What the thesis' own C++ code computes, written out plainly for the tests (issue #19): first
its tile coder (Shariff's, the same on both of its branches), as ``docs/design.md`` §13
describes it. The agents that use it follow here, reference first, before any kernel.

A dimension of the tile coder is (signed, bounded, width, tiles, offsets). A state is clipped to
[lo, hi] with ``hi = width * tiles - 1e-8`` and ``lo = -hi`` if signed else 0; a dimension has
``tiles * (2 if signed else 1) + (1 if bounded else 0)`` cells. For each subspace size in
``subspaces`` every combination of that many dimensions (lexicographic) is a subspace with the
product of its dimensions' offsets as tilings (every offset vector, the last dimension changing
fastest; offset ``width * o / offsets``); a tiling's features are its subspace's cells, numbered
with the first dimension changing fastest, after every earlier tiling's. A tiling of a subspace
with T tilings weighs ``T ** -exponent``, the active weights normalised to unit length.
"""

import itertools
import math
from dataclasses import dataclass

import numpy as np
from scipy import special


@dataclass(frozen=True)
class Dimension:
    signed: bool
    bounded: bool
    width: float
    tiles: int
    offsets: int

    @property
    def cells(self) -> int:
        return self.tiles * (2 if self.signed else 1) + (1 if self.bounded else 0)

    def clip(self, x: float) -> float:
        hi = self.width * self.tiles - 1e-8
        return min(max(x, -hi if self.signed else 0.0), hi)


@dataclass(frozen=True)
class TileCoder:
    dims: tuple[Dimension, ...]
    subspaces: tuple[int, ...] = (0, 1, 2)
    exponent: float = 0.5

    def tilings(self) -> list[tuple[tuple[int, ...], tuple[int, ...], int]]:
        """Every tiling in order: (its subspace's dimensions, its offset vector, its subspace's tilings)."""
        out = []
        for d in self.subspaces:
            for subspace in itertools.combinations(range(len(self.dims)), d):
                count = math.prod(self.dims[i].offsets for i in subspace)
                for offsets in itertools.product(*(range(self.dims[i].offsets) for i in subspace)):
                    out.append((subspace, offsets, count))
        return out

    def total(self) -> int:
        return sum(math.prod(self.dims[i].cells for i in s) for s, _, _ in self.tilings())

    def weights(self) -> list[float]:
        """The weight of each tiling's active feature (unit L2 norm over the tilings)."""
        raw = [count ** -self.exponent for _, _, count in self.tilings()]
        norm = math.sqrt(sum(r * r for r in raw))
        return [r / norm for r in raw]

    def active(self, state: tuple[float, ...]) -> list[int]:
        """The active feature of each tiling, in the tilings' order."""
        x = [dim.clip(v) for dim, v in zip(self.dims, state, strict=True)]
        out, base = [], 0
        for subspace, offsets, _ in self.tilings():
            index, stride = 0, 1
            for i, o in zip(subspace, offsets, strict=True):
                dim = self.dims[i]
                cell = math.floor((x[i] - dim.width * o / dim.offsets) / dim.width) % dim.cells
                index += cell * stride
                stride *= dim.cells
            out.append(base + index)
            base += stride
        return out


@dataclass(frozen=True)
class GridCoder:
    """The correct agents' tile coder (design §2) with the code's layout: each variable clipped to
    [low, high] and cut into ``tiles``, its tiling at offset o in cell ``floor((x - low) / width +
    o / offsets)`` of ``tiles + 1``; tilings, numbering and weights ordered as ``TileCoder``'s."""
    low: tuple[float, ...]
    high: tuple[float, ...]
    tiles: tuple[int, ...]
    offsets: int

    def _coder(self) -> TileCoder:  # the same subspaces, offset vectors and cell counts
        return TileCoder(tuple(Dimension(False, True, 1.0, n, self.offsets) for n in self.tiles))

    def total(self) -> int:
        return self._coder().total()

    def weights(self) -> list[float]:
        return self._coder().weights()

    def active(self, state: tuple[float, ...]) -> list[int]:
        out, base = [], 0
        for subspace, offsets, _ in self._coder().tilings():
            index, stride = 0, 1
            for i, o in zip(subspace, offsets, strict=True):
                width = (self.high[i] - self.low[i]) / self.tiles[i]
                x = min(max(state[i], self.low[i]), self.high[i])
                cell = min(max(math.floor((x - self.low[i]) / width + o / self.offsets), 0), self.tiles[i])
                index += cell * stride
                stride *= self.tiles[i] + 1
            out.append(base + index)
            base += stride
        return out


def grid_coder(env: str, shift: tuple[float, ...]) -> GridCoder:
    """The correct agents' default coder of ``env`` (its registered ranges), moved into the code's
    coordinates by ``shift``."""
    from core.envs import environment

    e = environment(env)
    return GridCoder(tuple(v.low + d for v, d in zip(e.variables, shift, strict=True)),
                     tuple(v.high + d for v, d in zip(e.variables, shift, strict=True)),
                     tuple(v.tiles for v in e.variables), e.offsets)


# the code's configurations (design §13): cart pole (x, x_dot, theta, theta_dot) and
# mountain car (position shifted by +1.2, velocity)
CARTPOLE_SINGLE = TileCoder((Dimension(True, True, 0.96, 8, 8), Dimension(True, False, 0.4, 8, 8),
                             Dimension(True, True, 0.0836, 8, 8), Dimension(True, False, 0.275, 8, 8)))
CARTPOLE_MULTI = TileCoder((Dimension(True, True, 0.96, 10, 10), Dimension(True, False, 0.4, 10, 10),
                            Dimension(True, True, 0.0836, 10, 10), Dimension(True, False, 0.275, 10, 10)))
MOUNTAINCAR_SINGLE = TileCoder((Dimension(False, True, 0.18, 10, 10), Dimension(True, True, 0.014, 10, 10)))
MOUNTAINCAR_MULTI = TileCoder((Dimension(False, True, 0.18, 10, 16), Dimension(True, True, 0.014, 10, 16)))


# --- random streams: the code draws from std::mt19937 (libstdc++) -----------------------------

class Mt19937:
    """std::mt19937 seeded as ``std::mt19937(seed)`` (NumPy's MT19937 with the legacy seeding is
    the same generator), with the two ways the code turns its 32-bit draws into numbers."""

    MAX = 2**32 - 1

    def __init__(self, seed: int) -> None:
        self._bits = np.random.MT19937(0)
        self._bits._legacy_seeding(seed)

    def draw(self) -> int:
        return int(self._bits.random_raw())

    def fraction(self) -> float:
        """``(double)rng() / rng.max()``: the closed interval [0, 1] (the code's resets and type choices)."""
        return self.draw() / self.MAX

    def uniform(self, a: float, b: float) -> float:
        """``std::uniform_real_distribution<double>(a, b)(rng)``: libstdc++'s generate_canonical
        takes two 32-bit draws, (r0 + r1 * 2^32) / 2^64, then a + (b - a) * that."""
        r0, r1 = self.draw(), self.draw()
        canonical = (r0 + r1 * 2.0**32) / 2.0**64
        if canonical >= 1.0:
            canonical = math.nextafter(1.0, 0.0)
        return a + (b - a) * canonical


# --- learners: the code's truncated trace, TD critic and Gaussian actor --------------------------

def trace_length(decay: float) -> int:
    """How many pushed vectors a trace keeps: ceil(ln 0.05 / ln decay), 1 for no decay."""
    return math.ceil(math.log(0.05) / math.log(decay)) if decay > 0 else 1


class LinearTrace:
    """The code's ``linear_function_approx``: weights over the features (each state's value starts
    at ``initial``) and a truncated accumulating trace of its last pushed (features, scale)."""

    def __init__(self, n_features: int, fw: list[float], decay: float, initial: float = 0.0) -> None:
        self.fw = fw
        self.decay = decay
        self.length = trace_length(decay)
        self.w = np.full(n_features, initial / sum(fw))
        self.history: list[tuple[list[int], float]] = []  # newest first

    def value(self, x: list[int]) -> float:
        """The value at features x (none: a learner that has not acted yet sees 0)."""
        return float(sum(self.w[i] * f for i, f in zip(x, self.fw, strict=False)))

    def push(self, x: list[int], scale: float) -> None:
        if len(self.history) >= self.length:
            self.history.pop()
        self.history.insert(0, (x, scale))

    def step(self, delta: float) -> None:
        """w += delta * z, z = sum_k decay^k scale_k phi(x_k) over the kept entries, newest first."""
        for k, (x, scale) in enumerate(self.history):
            for i, f in zip(x, self.fw, strict=False):
                self.w[i] += delta * self.decay**k * scale * f


def phi(x: float) -> float:
    return math.exp(-0.5 * x * x) / math.sqrt(2 * math.pi)


def big_phi(x: float) -> float:
    return 0.5 * math.erfc(-x / math.sqrt(2))


class GaussianActor:
    """The code's ``policy_gradient_actor``: a Gaussian over [a_min, a_max] (truncated there, or
    not), its mean linear in the features and clipped to 3 sigma beyond the range, its sigma a
    squashed linear preference between sigma_min and sigma_max; steps of alpha * variance."""

    def __init__(self, n_features: int, fw: list[float], a_min: float, a_max: float, sigma_min: float,
                 sigma_max: float, mu0: float, sigma0: float, decay: float, alpha: float, truncated: bool) -> None:
        self.a_min, self.a_max, self.sigma_min, self.sigma_max = a_min, a_max, sigma_min, sigma_max
        self.alpha, self.truncated = alpha, truncated
        self.mu = LinearTrace(n_features, fw, decay, mu0)
        self.pref = LinearTrace(n_features, fw, decay, math.log((sigma0 - sigma_min) / (sigma_max - sigma0)))
        self.x: list[int] = []  # the features and action it last acted at
        self.a = 0.0

    def distribution(self, x: list[int]) -> tuple[float, float, float, float]:
        """(clipped mean, sigma, alpha, beta) at features x: alpha and beta the range's standard scores
        (-inf, inf when not truncated)."""
        sigma = self.sigma_min + (self.sigma_max - self.sigma_min) * (1 + math.tanh(self.pref.value(x) / 2)) / 2
        mu = min(max(self.mu.value(x), self.a_min - 3 * sigma), self.a_max + 3 * sigma)
        if not self.truncated:
            return mu, sigma, -math.inf, math.inf
        return mu, sigma, (self.a_min - mu) / sigma, (self.a_max - mu) / sigma

    def act(self, rng: Mt19937, x: list[int]) -> float:
        """Inverse-CDF sampling with one uniform draw; the sample is not clipped."""
        mu, sigma, lo, hi = self.distribution(x)
        u = rng.uniform(big_phi(lo), big_phi(hi))
        self.x, self.a = x, mu + sigma * (-math.sqrt(2) * float(special.erfcinv(2 * u)))
        return self.a

    def gradients(self, x: list[int], a: float) -> tuple[float, float, float]:
        """(d log pi / d mu, d log pi / d preference, the distribution's variance) at x and a."""
        mu, sigma, lo, hi = self.distribution(x)
        z = (a - mu) / sigma
        g_mu = g_sigma = 0.0
        if self.truncated:
            mass = big_phi(hi) - big_phi(lo)
            p_lo, p_hi = phi(lo) / mass, phi(hi) / mass
            g_mu = p_hi - p_lo
            g_sigma = hi * p_hi - lo * p_lo
            if not math.isfinite(g_sigma):
                g_sigma = 0.0
        variance = sigma**2 * (1 - g_sigma - g_mu**2)
        span = self.sigma_max - self.sigma_min
        d_pref = (z * z - 1 + g_sigma) / sigma * (sigma - self.sigma_min) * (1 - (sigma - self.sigma_min) / span)
        return (z + g_mu) / sigma, d_pref, variance

    def learn(self, delta: float) -> None:
        """A step at the features and action it last acted at, with the current weights."""
        d_mu, d_pref, variance = self.gradients(self.x, self.a)
        step = self.alpha * variance
        self.mu.push(self.x, d_mu)
        self.mu.step(step * delta)
        self.pref.push(self.x, d_pref)
        self.pref.step(step * delta)


# --- environments, as the code steps and resets them ---------------------------------------------

class CodeCartPole:
    """Cart pole of the code: a continuous force of clip(a, -1, 1) N, Euler steps of dt 0.02, failure
    past 2.4 m or 0.2095 rad (strict; ``rounded_angle`` off: 12 degrees), resets drawn as four
    fractions of mt19937 (closed interval)."""

    def __init__(self, rounded_angle: bool = True) -> None:
        self.state = [0.0, 0.0, 0.0, 0.0]
        self.angle = 0.2095 if rounded_angle else 12 * 2 * math.pi / 360

    def reset(self, rng: Mt19937) -> None:
        self.state = [rng.fraction() * 0.1 - 0.05 for _ in range(4)]  # x, x_dot, theta, theta_dot in order

    def step(self, action: float, dt: float = 0.02) -> bool:
        """One step with ``action`` (clipped to [-1, 1], a force of as many newtons); whether it failed."""
        force = min(max(action, -1.0), 1.0)
        x, x_dot, theta, theta_dot = self.state
        sin, cos = math.sin(theta), math.cos(theta)
        temp = (force + 0.05 * theta_dot * theta_dot * sin) / 1.1
        theta_acc = (9.8 * sin - cos * temp) / (0.5 * (4.0 / 3.0 - 0.1 * cos * cos / 1.1))
        x_acc = temp - 0.05 * theta_acc * cos / 1.1
        self.state = [x + dt * x_dot, x_dot + dt * x_acc, theta + dt * theta_dot, theta_dot + dt * theta_acc]
        x, _, theta, _ = self.state
        return x < -2.4 or x > 2.4 or theta < -self.angle or theta > self.angle


class CodeMountainCar:
    """Mountain car of the code, its position shifted by +1.2 (range [0, 1.8], goal 1.65, no
    condition on the velocity); every reset at 0.6 (-0.6 in Gymnasium's coordinates), since
    ``rng() / rng.max()`` divides unsigned integers (one draw)."""

    def __init__(self, fixed_start: bool = True, any_speed: bool = True) -> None:
        self.state = [0.0, 0.0]
        self.fixed_start = fixed_start  # off: the division the code meant, uniform on [0.6, 0.8]
        self.any_speed = any_speed  # off: the goal also needs v >= 0, as Gymnasium's

    def reset(self, rng: Mt19937) -> None:
        fraction = rng.draw() // Mt19937.MAX if self.fixed_start else rng.fraction()
        self.state = [fraction * 0.2 + 0.6, 0.0]

    def step(self, action: float, dt: float = 1.0) -> bool:
        """One step with ``action`` (clipped to [-1, 1]); whether it reached the goal."""
        u = min(max(action, -1.0), 1.0)
        p, v = self.state
        v += dt * (u * 0.0015 - 0.0025 * math.cos(3 * (p - 1.2)))
        v = min(max(v, -0.07), 0.07)
        p = min(max(p + dt * v, 0.0), 1.8)
        if p == 0 and v < 0:
            v = 0.0
        self.state = [p, v]
        return p >= 1.65 and (self.any_speed or v >= 0)


# --- the agents and the loop (docs: design §13) --------------------------------------------------

class TdCritic(LinearTrace):
    """The code's ``td_critic``: a linear value with the features it last saw."""

    def __init__(self, coder_total: int, fw: list[float], decay: float, alpha: float) -> None:
        super().__init__(coder_total, fw, decay)
        self.alpha = alpha
        self.x: list[int] = []

    def evaluate(self, x_next: list[int], reward: float, terminal: bool) -> float:
        """delta = r + (0 if terminal else V(x')) - V(x); push (x, 1); w += alpha delta z; x <- x'."""
        delta = reward + (0.0 if terminal else self.value(x_next)) - self.value(self.x)
        self.push(self.x, 1.0)
        self.step(self.alpha * delta)
        self.x = x_next
        return delta


def low_level_step(critics: list[TdCritic], actors: list["GaussianActor"], chosen: int, x_next: list[int],
                   reward: float, terminal: bool, stale: bool = True, best_bootstrap: bool = True) -> float:
    """The multilevel agents' low level: the chosen type's critic learns from
    ``r + V(s') - V_chosen(s)``, V(s') the best type's (the code) or the chosen one's.

    ``stale`` (the code's ``evaluate_multi`` and its two ``learn`` calls): the other critic neither
    pushes nor steps (its trace decays only with its own pushes), and *both* actors learn, each at the
    features and action it last acted at. Else (Algorithms 1 and 2): every trace decays, only the
    chosen type's adds its term, every learner steps (the unchosen actor at the chosen one's state,
    with its own variance there). Every critic then sees x'."""
    critic = critics[chosen]
    ahead = max(c.value(x_next) for c in critics) if best_bootstrap else critic.value(x_next)
    delta = reward + (0.0 if terminal else ahead) - critic.value(critic.x)
    if stale:
        critic.push(critic.x, 1.0)
        critic.step(critic.alpha * delta)
        for actor in actors:
            actor.learn(delta)
    else:
        for k, c in enumerate(critics):
            c.push(c.x, 1.0 if k == chosen else 0.0)
            c.step(c.alpha * delta)
        at, a = actors[chosen].x, actors[chosen].a
        for k, actor in enumerate(actors):
            d_mu, d_pref, variance = actor.gradients(at, a)
            scale = 1.0 if k == chosen else 0.0
            actor.mu.push(at, d_mu * scale)
            actor.mu.step(actor.alpha * variance * delta)
            actor.pref.push(at, d_pref * scale)
            actor.pref.step(actor.alpha * variance * delta)
    for c in critics:
        c.x = x_next
    return delta


@dataclass(frozen=True)
class CodeProblem:
    """What the code's framework knows of an environment."""
    name: str  # "cartpole" or "mountaincar"
    single: TileCoder
    multi: TileCoder
    correct: GridCoder

    def make(self, p: dict | None = None) -> "CodeCartPole | CodeMountainCar":
        p = p or {}
        if self.name == "cartpole":
            return CodeCartPole(p.get("rounded_angle", True))
        return CodeMountainCar(p.get("fixed_start", True), p.get("goal_at_any_speed", True))

    def coder(self, p: dict, code: "TileCoder") -> "TileCoder | GridCoder":
        """``code`` unless the switch ``code_tiles`` is off."""
        return code if p.get("code_tiles", True) else self.correct

    def reward(self, terminal: bool) -> float:
        """Cart pole: -1 on a failure, else 0; mountain car: 0 on the goal, else -1."""
        if self.name == "cartpole":
            return -1.0 if terminal else 0.0
        return 0.0 if terminal else -1.0


PROBLEMS = {"cartpole": CodeProblem("cartpole", CARTPOLE_SINGLE, CARTPOLE_MULTI, grid_coder("cartpole", (0.0,) * 4)),
            "mountaincar": CodeProblem("mountaincar", MOUNTAINCAR_SINGLE, MOUNTAINCAR_MULTI,
                                       grid_coder("mountaincar", (1.2, 0.0)))}

# the departures of the code's tile coder and simulators, which every agent is subject to
CODER_AND_SIMULATORS = {
    "code_tiles": "the code's tile coder: theta's tiles 0.0836 rad wide (else 0.0838), twice the ranges of x, "
                  "theta and mountain car's velocity, unbounded speeds aliasing their extreme cells (else the "
                  "correct agents' coder with the environment's default ranges, tiles and offsets)",
    "rounded_angle": "cart pole: it fails past 0.2095 rad (else 12 degrees, 0.20944)",
    "goal_at_any_speed": "mountain car: the goal is p >= 0.45 whatever the speed (else also v >= 0)",
}


# the departures of the code's single-level agent from the text, each a switch (True: as the code)
AC_SWITCHES = {
    "terminal_value_zero": "at a failure or goal V(s') is 0 though learning continues (else the reset "
                           "state's value)",
    "tenfold_action": "cart pole: the action sent is 10 a (then clipped to a force of +-1 N)",
    "shared_decay": "cart pole: the critic decays with lambda_theta",
    "single_level_tiles": "its own tile coder (cart pole 8 tiles x 8 offsets, mountain car 10 offsets), not the "
                          "multilevel agents' (10 x 10, 16)",
    "absolute_sigma": "sigma in [1/64, 1/2] from 1/8 (else W/64, W/4, W/8 of its width W = 2)",
    **CODER_AND_SIMULATORS,
}


class CodeAc:
    """``--agent-type 0`` (``gauss_agent``): a TD critic and a Gaussian actor on [-1, 1], sigma in
    [1/64, 1/2], mu0 0, sigma0 1/8; the average reward from the same delta. On cart pole the
    action sent is 10 a (then clipped to a force of +-1 N), and the critic decays with lambda_theta.
    Each departure is a switch of ``AC_SWITCHES`` (``p[name]``, default True)."""

    def __init__(self, problem: CodeProblem, p: dict) -> None:
        self.on = {name: p.get(name, True) for name in AC_SWITCHES}
        self.problem = problem
        self.coder = problem.coder(p, problem.single if self.on["single_level_tiles"] else problem.multi)
        fw, total = self.coder.weights(), self.coder.total()
        cartpole = problem.name == "cartpole"
        lambda_w = p["lambda_theta"] if cartpole and self.on["shared_decay"] else p["lambda_w"]
        self.critic = TdCritic(total, fw, lambda_w, p["alpha_w"])
        s_min, s_max, s0 = (1 / 64, 1 / 2, 1 / 8) if self.on["absolute_sigma"] else (2 / 64, 2 / 4, 2 / 8)
        self.actor = GaussianActor(total, fw, -1.0, 1.0, s_min, s_max, 0.0, s0, p["lambda_theta"], p["alpha_theta"],
                                   p["truncated"])
        self.scale = 10.0 if cartpole and self.on["tenfold_action"] else 1.0
        self.alpha_r, self.r_bar = p["alpha_r"], 0.0

    def initialize(self, rng: Mt19937, state: list[float]) -> float:
        x = self.coder.active(tuple(state))
        self.critic.x = x
        return self.scale * self.actor.act(rng, x)

    def update(self, rng: Mt19937, state: list[float], reward: float, terminal: bool) -> float:
        x = self.coder.active(tuple(state))
        delta = self.critic.evaluate(x, reward - self.r_bar, terminal and self.on["terminal_value_zero"])
        self.actor.learn(delta)
        self.r_bar += self.alpha_r * delta
        return self.scale * self.actor.act(rng, x)


# the departures of the code's CATV from Algorithm 2 and the text, each a switch (True: as the code)
CATV_SWITCHES = {
    "terminal_value_zero": "at a failure or goal V(s') is 0 though learning continues (else the reset "
                           "state's value)",
    "greedy_nan": "the greedy type is always backward (the code compares NaNs)",
    "ties_backward": "with greedy_nan off: a tie of the type values is backward, as the code's '>' (else at "
                     "random, from the exploration stream)",
    "shared_exploration": "the exploration stream is seeded 0 for every trial (else from the trial's seed)",
    "stale_unchosen": "the unchosen critic neither decays nor steps, the unchosen actor relearns its last sample "
                      "(else every trace decays, only the chosen adds, every learner steps)",
    "unconfined_types": "an untruncated sample is not clipped to its type's interval",
    "no_average_reward": "cart pole: the TD error has no average reward",
    "shared_decay": "cart pole: the critics decay with lambda_theta",
    "shared_range": "cart pole: both types act on [-1, 1] (else forward [0, 1], backward [-1, 0])",
    "absolute_sigma": "sigma in [1/64, 1/4] from 1/8, whatever the type's width (else W/64, W/4, W/8)",
    "off_center_mean": "cart pole: the means start at +-0.5 (else mid-interval)",
    **CODER_AND_SIMULATORS,
}


def type_actors(total: int, fw: list[float], p: dict, shared_range: bool, off_center: bool,
                absolute_sigma: bool) -> tuple[list[tuple[float, float]], list[GaussianActor]]:
    """The multilevel agents' two Gaussian actors (forward, backward) and their intervals: the
    code's on [-1, 1] both (``shared_range``), from means +-0.5 (``off_center``), sigma in
    [1/64, 1/4] from 1/8 (``absolute_sigma``); else the halves, mid-interval, W/64, W/4, W/8."""
    ranges = [(-1.0, 1.0), (-1.0, 1.0)] if shared_range else [(0.0, 1.0), (-1.0, 0.0)]
    actors = []
    for (lo, hi), mu_code in zip(ranges, (0.5, -0.5), strict=True):
        width = hi - lo
        s_min, s_max, s0 = (1 / 64, 1 / 4, 1 / 8) if absolute_sigma else (width / 64, width / 4, width / 8)
        actors.append(GaussianActor(total, fw, lo, hi, s_min, s_max, mu_code if off_center else (lo + hi) / 2, s0,
                                    p["lambda_theta"], p["alpha_theta"], p["truncated"]))
    return ranges, actors


def act_in_type(actors: list[GaussianActor], ranges: list[tuple[float, float]], chosen: int, confine: bool,
                rng: Mt19937, x: list[int]) -> float:
    """The chosen type's sample, clipped to its interval if ``confine``."""
    a = actors[chosen].act(rng, x)
    if confine:
        lo, hi = ranges[chosen]
        a = min(max(a, lo), hi)
    return a


class CodeCatv:
    """``--agent-type 2`` (``multi_gauss_agent``, Algorithm 2 as the code runs it): two critics (also
    the types' values) and two Gaussian actors; both actors learn from every delta, each at the
    features and action it last acted at; the type is "backward" unless the exploration stream
    (mt19937 seeded 0, the same for every seed) picks one at random: the greedy test compares NaNs.
    Cart pole: both actors on [-1, 1] (mu0 +-0.5), no average reward, lambda_w = lambda_theta.
    Mountain car: forward on [0, 1], backward on [-1, 0] (an untruncated sample is not confined to
    its half); the average reward from delta. Each departure is a switch of ``CATV_SWITCHES``
    (``p[name]``, default True); the chosen type's index: 0 forward, 1 backward."""

    def __init__(self, problem: CodeProblem, p: dict, seed: int = 0) -> None:
        self.on = {name: p.get(name, True) for name in CATV_SWITCHES}
        self.problem, self.coder = problem, problem.coder(p, problem.multi)
        fw, total = self.coder.weights(), self.coder.total()
        cartpole = problem.name == "cartpole"
        lambda_w = p["lambda_theta"] if cartpole and self.on["shared_decay"] else p["lambda_w"]
        self.critics = [TdCritic(total, fw, lambda_w, p["alpha_w"]) for _ in range(2)]  # forward, backward
        self.ranges, self.actors = type_actors(total, fw, p, cartpole and self.on["shared_range"],
                                               cartpole and self.on["off_center_mean"], self.on["absolute_sigma"])
        self.epsilon, self.alpha_r, self.r_bar = p["epsilon"], p["alpha_r"], 0.0
        self.average_reward = not (cartpole and self.on["no_average_reward"])
        self.confine = not p["truncated"] and not self.on["unconfined_types"]
        self.types = Mt19937(0 if self.on["shared_exploration"] else seed + 1_000_003)
        self.chosen = 1

    def _choose(self, x: list[int]) -> int:
        """Epsilon-greedy over the critics' values at x (the code: greedy means backward)."""
        if self.epsilon > 0 and self.types.fraction() < self.epsilon:
            return 0 if self.types.fraction() < 0.5 else 1
        if self.on["greedy_nan"]:
            return 1
        forward, backward = self.critics[0].value(x), self.critics[1].value(x)
        if forward == backward and not self.on["ties_backward"]:
            return 0 if self.types.fraction() < 0.5 else 1
        return 0 if forward > backward else 1  # ties backward, as the code's ">"

    def _act(self, rng: Mt19937, x: list[int]) -> float:
        return act_in_type(self.actors, self.ranges, self.chosen, self.confine, rng, x)

    def initialize(self, rng: Mt19937, state: list[float]) -> float:
        x = self.coder.active(tuple(state))
        for c in self.critics:
            c.x = x
        self.chosen = self._choose(x)
        return self._act(rng, x)

    def update(self, rng: Mt19937, state: list[float], reward: float, terminal: bool) -> float:
        x = self.coder.active(tuple(state))
        r = reward - self.r_bar if self.average_reward else reward
        zero = terminal and self.on["terminal_value_zero"]
        delta = low_level_step(self.critics, self.actors, self.chosen, x, r, zero, self.on["stale_unchosen"])
        if self.average_reward:
            self.r_bar += self.alpha_r * delta
        self.chosen = self._choose(x)
        return self._act(rng, x)


# the departures of the code's double actor-critic from Algorithm 1, each a switch (True: as the code)
DAC_SWITCHES = {
    "terminal_value_zero": "at a failure or goal V(s') is 0 though learning continues (else the reset "
                           "state's value)",
    "type_level_average": "the average reward moves with the type level's error (else the low level's)",
    "raw_low_reward": "the low level learns from the raw reward (else r - r_bar)",
    "best_type_bootstrap": "the low level bootstraps from the best type's value at s' (else the chosen type's)",
    "eligibility_at_next": "the softmax's probabilities and eligibility are taken at s' (else at s)",
    "type_decay_theta": "the type critic's trace decays with lambda_theta (else lambda_w)",
    "stale_unchosen": "the unchosen critic neither decays nor steps, the unchosen actor relearns its last sample",
    "shared_exploration": "the type stream is seeded 0 for every trial (else from the trial's seed)",
    "shared_range": "both types act on [-1, 1], on mountain car too (else forward [0, 1], backward [-1, 0])",
    "off_center_mean": "the means start at +-0.5 (else mid-interval)",
    "absolute_sigma": "sigma in [1/64, 1/4] from 1/8, whatever the type's width (else W/64, W/4, W/8)",
    "unconfined_types": "with shared_range off: an untruncated sample is not clipped to its type's interval",
    **CODER_AND_SIMULATORS,
}


class CodeDoubleAc:
    """The double actor-critic as the code runs it (``multi_gauss_4_agent``, Algorithm 1): a type
    level on *binary* features (dense critic w_hat over the N features, softmax actor theta_hat over
    2N: backward at x, forward at x + N, dense accumulating traces decayed by lambda_theta) and the
    CATV's two critics and two actors below it (both actors on [-1, 1] on either problem: the file is
    a copy of cart pole's). Its probabilities and eligibility are taken at s'; the average reward
    moves with the type level's error; the low level learns from the raw reward with the best type's
    value at s'; the type is backward iff an mt19937 seeded 0 draws below p_backward(s').
    Parameters name what they drive: alpha_w_hat / alpha_theta_hat the type critic / actor (the
    code's --alpha-u / --alpha-v), alpha_w / alpha_theta the Gaussian critics / actors (--alpha-vv /
    --alpha-uu). On cart pole it runs on the CATV's tile coder (the code's crashes, design §13)."""

    def __init__(self, problem: CodeProblem, p: dict, seed: int = 0) -> None:
        self.on = {name: p.get(name, True) for name in DAC_SWITCHES}
        self.problem, self.coder = problem, problem.coder(p, problem.multi)
        fw, total = self.coder.weights(), self.coder.total()
        self.n = total
        self.w_hat, self.theta_hat = np.zeros(total), np.zeros(2 * total)
        self.z_w, self.z_theta = np.zeros(total), np.zeros(2 * total)
        self.critics = [TdCritic(total, fw, p["lambda_w"], p["alpha_w"]) for _ in range(2)]  # forward, backward
        self.ranges, self.actors = type_actors(total, fw, p, self.on["shared_range"], self.on["off_center_mean"],
                                               self.on["absolute_sigma"])
        self.confine = not p["truncated"] and not self.on["unconfined_types"]
        self.lam, self.alpha_w_hat, self.alpha_theta_hat = p["lambda_theta"], p["alpha_w_hat"], p["alpha_theta_hat"]
        self.lam_w = p["lambda_theta"] if self.on["type_decay_theta"] else p["lambda_w"]
        self.alpha_r, self.r_bar = p["alpha_r"], 0.0
        self.types = Mt19937(0 if self.on["shared_exploration"] else seed + 1_000_003)
        self.x: list[int] = []
        self.chosen = 1

    def _act(self, rng: Mt19937, x: list[int]) -> float:
        return act_in_type(self.actors, self.ranges, self.chosen, self.confine, rng, x)

    def _p_backward(self, x: list[int]) -> float:
        b = sum(self.theta_hat[i] for i in x)
        f = sum(self.theta_hat[i + self.n] for i in x)
        top = max(b, f)
        eb, ef = math.exp(b - top), math.exp(f - top)
        return eb / (eb + ef)

    def _choose(self, x: list[int]) -> int:
        return 1 if self.types.fraction() < self._p_backward(x) else 0

    def initialize(self, rng: Mt19937, state: list[float]) -> float:
        x = self.coder.active(tuple(state))
        self.x = x
        for c in self.critics:
            c.x = x
        self.chosen = self._choose(x)
        return self._act(rng, x)

    def update(self, rng: Mt19937, state: list[float], reward: float, terminal: bool) -> float:
        x = self.coder.active(tuple(state))
        at = x if self.on["eligibility_at_next"] else self.x  # where the softmax's eligibility is taken
        p_b = self._p_backward(at)
        r_bar = self.r_bar  # this step's; both levels see the same
        delta_hat = reward - r_bar
        self.z_theta *= self.lam
        self.z_w *= self.lam_w
        for i in self.x:
            delta_hat -= self.w_hat[i]
            self.z_w[i] += 1.0
        zero = terminal and self.on["terminal_value_zero"]
        if not zero:
            delta_hat += sum(self.w_hat[i] for i in x)
        backward = 1.0 if self.chosen == 1 else 0.0
        for i in at:
            self.z_theta[i] += backward - p_b
            self.z_theta[i + self.n] += (1.0 - backward) - (1.0 - p_b)
        self.w_hat += self.alpha_w_hat * delta_hat * self.z_w
        self.theta_hat += self.alpha_theta_hat * delta_hat * self.z_theta
        low_reward = reward if self.on["raw_low_reward"] else reward - r_bar
        delta = low_level_step(self.critics, self.actors, self.chosen, x, low_reward, zero,
                               self.on["stale_unchosen"], self.on["best_type_bootstrap"])
        self.r_bar += self.alpha_r * (delta_hat if self.on["type_level_average"] else delta)
        self.x = x
        self.chosen = self._choose(x)
        return self._act(rng, x)


def code_trial(env: str, agent: str, p: dict, steps: int, seed: int,
               record: list[tuple[int, float]] | None = None) -> tuple[float, int]:
    """A continuing run as the code's framework runs it: the simulator is built (one reset) and
    reset again; at a failure or goal it is reset *before* the agent's update, which sees the new
    state with terminal set. Returns (total return, failures or goals). ``agent_rng`` samples the
    actions, ``init_rng`` the resets, both mt19937 seeded with the seed; ``record`` gets each step's
    (type, action sent)."""
    problem = PROBLEMS[env]
    agent_rng, init_rng = Mt19937(seed), Mt19937(seed)
    sim = problem.make(p)
    sim.reset(init_rng)
    sim.reset(init_rng)
    learner = CodeAc(problem, p) if agent == "thesis_ac" else \
        {"thesis_catv": CodeCatv, "thesis_double_ac": CodeDoubleAc}[agent](problem, p, seed)
    action = learner.initialize(agent_rng, sim.state)
    total, events = 0.0, 0
    for _ in range(steps):
        if record is not None:
            record.append((getattr(learner, "chosen", 0), action))
        terminal = sim.step(action)
        reward = problem.reward(terminal)
        total += reward
        if terminal:
            sim.reset(init_rng)
            events += 1
        action = learner.update(agent_rng, sim.state, reward, terminal)
    return total, events
