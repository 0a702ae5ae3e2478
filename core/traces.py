"""Truncated accumulating eligibility traces at a cost per step that does not grow with L.

design §3: each learner keeps ``z_t = sum_{k<L} lambda^k v_{t-k}`` with
``v_j = g_j x(s_j)`` and steps ``w <- w + step_t z_t`` (``step_t`` = step size
times TD error).  Looping over the L stored vectors every step costs
O(L x active features).  Regrouped by vector, the same sum says that ``v_j``
adds ``c_j v_j`` to ``w`` in all, with ``c_j = sum_{t=j}^{j+L-1} step_t lambda^(t-j)``,
a scalar that is final L steps after ``j``.  So each learner keeps

- ``w``: the *committed* weights;
- for each uncommitted vector, the scalar ``c_j`` summed so far (O(L) scalars a step).

The true weights are ``w + sum_j c_j v_j`` over the uncommitted vectors, and their
value at a state ``s`` needs ``x(s_j) . x(s)`` for each of them.  Every tiling has
one active feature in a block of its own, so that product is a sum over the
tilings where the two states share their tile; each class of tiling (bias,
single, pair; ``core.tiles``) has one weight, so ``x(s_j) . x(s) = sum_class
weight^2 * matches`` with integer match counts.  A pair tiling matches where both
of its variables' tiles match, so with ``m_i`` the number of offsets at which
variable ``i``'s tiles match, the singles match ``sum_i m_i`` times and the pairs
``sum_{i<j} m_i m_j``: when the state moves, only the changed *single* tilings are
looked up in the stored states (O(changed singles x ring) exact integer operations),
not the many pair tilings each of them drags along.

Finished vectors are written into ``w`` in batches of ``COMMIT_EVERY``.  Successive
states share most tiles, so a batch is written by telescoping: with ``P_j`` the
running sum of the batch's coefficients, the batch adds ``P_last`` to each position's
last tile, and for every change of tile at a position between vectors ``j`` and
``j + 1`` (logged when the state moves) ``P_j`` to the old tile and ``-P_j`` to the
new one -- one pass over the active positions per batch plus two writes per change.  Between commits ``w`` does not
change, so the committed value at a new state is the old one plus the changed
tilings' differences; after a commit it is summed afresh (no drift).

The *history* (the recent states' active features and their match counts with the
current state) is shared by every learner; learners with one decay rate form a
*group* with a table ``w[feature, learner]``.  A learner that adds nothing at a
step (an unchosen type) pushes ``g = 0``: its trace still decays and its weights
still step.
"""

import math
from typing import NamedTuple

import numpy as np

from core.compiled import compiled, inlined

COMMIT_EVERY = 16
# features and positions, stored unsigned: numba adds a test for a negative index (Python's
# a[-1]) to every read with a signed index from memory, and these are most of the reads
FEATURE = np.uint32
TILED_BLOCK = 4096  # rows of initial weights tiled, then copied (``initial_weights``)


def trace_length(lam: float, threshold: float) -> int:
    """L = ceil(ln(threshold) / ln(lambda)), and 1 for lambda = 0 (design §3)."""
    if lam == 0.0:
        return 1
    return max(1, math.ceil(math.log(threshold) / math.log(lam)))


class History(NamedTuple):
    # FEATURE[ring, n_active]: active features of the state of step j in row j % ring
    ring_idx: np.ndarray
    # FEATURE[n_singles, ring]: the single positions' features again, position-major, so
    # that a changed single is looked up in all stored states in one contiguous run
    ring_single: np.ndarray
    # float64[3, ring]: per class, tilings where that state shares the current tile (whole
    # numbers, kept as floats for the products that use them)
    matches: np.ndarray
    var_count: np.ndarray  # int32[d, ring]: per variable, offsets where that state shares its tile
    sizes: np.ndarray  # int64[3]: active positions per class (bias, singles, pairs)
    changed: np.ndarray  # FEATURE[n_active]: the positions whose tile changed at the last move
    old: np.ndarray  # FEATURE[n_active]: their features before it
    # the log of tile changes: the move from the state of step j to that of j+1 as one run
    # of events ev_start[j % ring] .. + ev_n[j % ring] (old and new feature), the changes at
    # single positions first (ev_singles of them), then those at pairs (the bias never changes)
    ev_old: np.ndarray  # FEATURE[cap]
    ev_new: np.ndarray  # FEATURE[cap]
    ev_start: np.ndarray  # int64[ring]
    ev_n: np.ndarray  # int64[ring]
    ev_singles: np.ndarray  # int64[ring]
    ev_next: np.ndarray  # int64[1]: where the next move's run starts


class Group(NamedTuple):
    w: np.ndarray  # float64[n_features, K]: committed weights
    cw: np.ndarray  # float64[K, 3]: the weight of each class, per learner
    cw2: np.ndarray  # float64[n_kinds, 3]: the squares of the group's distinct rows of cw
    kind: np.ndarray  # int64[K]: which of them is learner k's
    ring_g: np.ndarray  # float64[K, ring]: the pushed vectors' coefficients g
    ring_c: np.ndarray  # float64[K, ring]: their sums c so far
    # float64[n_kinds, ring]: x(s_j).x(s) of each stored state j with the current state s, per
    # kind of class weights (learners with the same ones share a row: the same numbers),
    # refreshed when the state moves
    overlap: np.ndarray
    pw: np.ndarray  # float64[L]: lambda^(L-1-q): the decay of the vector q steps after the trace's oldest
    done: np.ndarray  # int64[1]: the last committed step


def make_history(n_active: int, sizes: np.ndarray, n_vars: int, longest: int) -> History:
    ring = longest + COMMIT_EVERY + 1
    # a move changes at most every position (a reset), and a run that would pass the end
    # starts at 0 instead: the ring's moves fit with one such gap to spare
    cap = (ring + 1) * n_active
    return History(np.zeros((ring, n_active), dtype=FEATURE), np.zeros((sizes[1], ring), dtype=FEATURE),
                   np.zeros((3, ring)),
                   np.zeros((n_vars, ring), dtype=np.int32),
                   sizes.astype(np.int64), np.zeros(n_active, dtype=FEATURE),
                   np.zeros(n_active, dtype=FEATURE),
                   np.zeros(cap, dtype=FEATURE), np.zeros(cap, dtype=FEATURE),
                   np.zeros(ring, dtype=np.int64), np.zeros(ring, dtype=np.int64),
                   np.zeros(ring, dtype=np.int64), np.zeros(1, dtype=np.int64))


def initial_weights(n_features: int, initial: np.ndarray) -> np.ndarray:
    """float64[n_features, K]: learner k's weight ``initial[k]`` on every feature."""
    k = len(initial)
    if not initial.any():
        return np.zeros((n_features, k))  # the allocator's zero pages
    # a block of tiled rows (a broadcast assignment to the strided columns takes 9 times as
    # long), copied over the rest while it is in the cache: a third of np.tile's time for all
    w = np.empty((n_features, k))
    block = min(TILED_BLOCK, n_features)
    w[:block] = np.tile(initial, block).reshape(block, k)
    for start in range(block, n_features, block):
        stop = min(start + block, n_features)
        w[start:stop] = w[: stop - start]
    return w


class GroupPlan(NamedTuple):
    """What a group's trials share whatever their seed: its learners' class weights and its
    decays (``Group``'s fields of those names; read, never written, by the loop)."""

    cw: np.ndarray
    cw2: np.ndarray
    kind: np.ndarray
    pw: np.ndarray


def plan_group(class_w: np.ndarray, lam: float, threshold: float) -> GroupPlan:
    """The plan of a group of ``len(class_w)`` learners (``class_w[k]``: its 3 class weights)."""
    kinds, kind = np.unique(class_w, axis=0, return_inverse=True)
    return GroupPlan(np.ascontiguousarray(class_w), kinds**2, kind.reshape(len(class_w)).astype(np.int64),
                     decays(lam, trace_length(lam, threshold)))


def make_group(w: np.ndarray, plan: GroupPlan, ring: int) -> Group:
    """A group of ``plan``'s learners on the weights ``w`` (``initial_weights``, or a workspace's
    table reset to them), nothing pushed yet."""
    k, kinds = plan.cw.shape[0], plan.cw2.shape[0]
    return Group(w, plan.cw, plan.cw2, plan.kind, np.zeros((k, ring)), np.zeros((k, ring)), np.zeros((kinds, ring)),
                 plan.pw, np.full(1, -1, dtype=np.int64))


class Written(NamedTuple):
    """The rows of the weights a trial may have written: every feature of a state it stored.
    A workspace (``core.workspace``) resets those rows alone to reuse the tables."""

    marked: np.ndarray  # bool[n_features]: whether a row is in ``rows``
    rows: np.ndarray  # FEATURE[n_features]: the marked rows, the first ``n_rows[0]`` of them
    n_rows: np.ndarray  # int64[1]
    upto: np.ndarray  # int64[1]: the last step whose move is marked


def no_rows_written(n_features: int) -> Written:
    """Nothing marked yet, for ``n_features`` rows (0: a trial that marks nothing)."""
    return Written(np.zeros(n_features, dtype=np.bool_), np.empty(n_features, dtype=FEATURE),
                   np.zeros(1, dtype=np.int64), np.full(1, -1, dtype=np.int64))


@compiled
def mark_state(idx, written):
    """Mark the active features ``idx`` (the first state's) as possibly written."""
    marked, rows, n_rows = written.marked, written.rows, written.n_rows
    for p in range(idx.shape[0] if marked.shape[0] > 0 else 0):
        f = idx[p]
        if not marked[f]:
            marked[f] = True
            rows[n_rows[0]] = f
            n_rows[0] += 1


@compiled
def mark_moves(history, t, written):
    """Mark the features that the moves of the steps since the last mark up to t brought in.

    Weights are written only at commits, and only on the features of the committed states:
    the first state's and those these moves brought in.  Called at least once every ring
    of steps, before the moves' records are overwritten, and before the commit they feed.
    The marking is written out here, not in a helper both share: inlined, the helper made
    numba count references to the arrays (tests/core/test_compiled.py)."""
    marked, rows, n_rows, upto = written.marked, written.rows, written.n_rows, written.upto
    ev_new, ev_start, ev_n = history.ev_new, history.ev_start, history.ev_n
    ring = ev_start.shape[0]
    # none where the trial's tables are not to be reused (an empty range, not a branch: numba
    # counts references in a branch around the loops)
    for j in range(upto[0] + 1 if marked.shape[0] > 0 else t + 1, t + 1):
        s = j % ring
        start = ev_start[s]
        for q in range(start, start + ev_n[s]):
            f = ev_new[q]
            if not marked[f]:
                marked[f] = True
                rows[n_rows[0]] = f
                n_rows[0] += 1
    upto[0] = t


@compiled
def reset_rows(w, written, initial):
    """w[f] = initial on every marked row f: a table given back is then exactly a fresh one."""
    rows, n_rows = written.rows, written.n_rows
    for i in range(n_rows[0]):
        f = rows[i]
        for k in range(initial.shape[0]):
            w[f, k] = initial[k]


@compiled
def forget_rows(written):
    """Nothing marked again (after every table of the trial is reset)."""
    marked, rows, n_rows, upto = written.marked, written.rows, written.n_rows, written.upto
    for i in range(n_rows[0]):
        marked[rows[i]] = False
    n_rows[0] = 0
    upto[0] = -1


def decays(lam: float, length: int) -> np.ndarray:
    """lambda^(L-1-q) for q < L, each by the C library's pow: NumPy's own power on an array takes
    its AVX-512 routines on a CPU that has them, whose last bits differ, and a trial then depends
    on the machine it ran on (seen: a 3,000-step cart pole trial failed 48 times on an Intel Xeon
    and 56 on an AMD EPYC)."""
    return np.array([math.pow(lam, q) for q in range(length - 1, -1, -1)], dtype=np.float64)


@compiled
def committed_values(group, sizes, idx, out):
    """out[k] = w_k . x(s) over the committed weights."""
    w, cw = group.w, group.cw
    for k in range(w.shape[1]):
        total = 0.0
        start = np.uint64(0)
        for cls in range(3):
            end = start + np.uint64(sizes[cls])
            total += cw[k, cls] * class_sum(w, k, idx, start, end)
            start = end
        out[k] = total


@inlined
def class_sum(w, k, features, start, end):
    """sum of learner k's weights over ``features[start:end]``, in four running sums in a
    fixed order: fast, and the same on every machine.  Positions unsigned (np.uint64):
    numba tests a signed index for Python's a[-1]."""
    one, four = np.uint64(1), np.uint64(4)
    a0 = a1 = a2 = a3 = 0.0
    i = start
    while i + four <= end:
        a0 += w[features[i], k]
        a1 += w[features[i + one], k]
        a2 += w[features[i + one + one], k]
        a3 += w[features[i + four - one], k]
        i += four
    while i < end:
        a0 += w[features[i], k]
        i += one
    return (a0 + a1) + (a2 + a3)


@inlined
def moved_committed_values(group, history, start, n_singles, m, values, out):
    """out = committed values at the new state, from ``values`` at the old one, whose
    features differ by the logged run of m changes from ``start`` (w unchanged).

    Two learners at a time: each learner's sum is a chain of dependent additions, and two
    chains side by side take the time of one (each still adds its terms in the same order)."""
    w, cw, ev_old, ev_new = group.w, group.cw, history.ev_old, history.ev_new
    # runs as views from 0: numba tests a signed index for Python's a[-1], not one from range(n)
    singles_old, singles_new = ev_old[start:start + n_singles], ev_new[start:start + n_singles]
    pairs_old, pairs_new = ev_old[start + n_singles:start + m], ev_new[start + n_singles:start + m]
    n = w.shape[1]
    for a in range(0, n, 2):
        b = min(a + 1, n - 1)  # the last learner of an odd number is summed twice, alike
        total_a, total_b = moved_sums(w, a, b, singles_old, singles_new, cw[a, 1], cw[b, 1], values[a], values[b])
        total_a, total_b = moved_sums(w, a, b, pairs_old, pairs_new, cw[a, 2], cw[b, 2], total_a, total_b)
        out[a] = total_a
        out[b] = total_b


@inlined
def moved_sums(w, a, b, old, new, weight_a, weight_b, total_a, total_b):
    """Learners a's and b's ``total`` plus their change of value over the changes old -> new
    of one class."""
    for q in range(old.shape[0]):
        o, f = old[q], new[q]
        total_a += weight_a * (w[f, a] - w[o, a])
        total_b += weight_b * (w[f, b] - w[o, b])
    return total_a, total_b


@inlined
def ring_runs(first, last, ring):
    """The slots of steps first..last (at most ``ring`` of them) as two runs: a..a_end, 0..b_end."""
    n = last - first + 1
    a = first % ring
    a_end = min(a + n, ring)
    return a, a_end, n - (a_end - a)


@inlined
def add_pending(group, last, out):
    """out[k] += sum_j c_jk g_jk x(s_j).x(s) over the uncommitted vectors j up to ``last``."""
    ring_g, ring_c, overlap, kind = group.ring_g, group.ring_c, group.overlap, group.kind
    first = max(group.done[0] + 1, 0)
    if last < first:
        return
    a, a_end, b_end = ring_runs(first, last, ring_g.shape[1])
    for k in range(ring_g.shape[0]):
        g, c, o = ring_g[k], ring_c[k], overlap[kind[k]]
        total = pending_sum(g[a:a_end], c[a:a_end], o[a:a_end], out[k])
        out[k] = pending_sum(g[:b_end], c[:b_end], o[:b_end], total)


@inlined
def pending_sum(g, c, overlap, total):
    """``total`` plus one learner's sum of c_j g_j x(s_j).x(s) over a run of slots."""
    for i in range(g.shape[0]):
        # a select, not a branch (which type a step chose is a coin's toss to the predictor):
        # + 0.0 leaves every total as it is, none being -0.0 (``commit_group``), and the
        # product is dropped where g is 0, c possibly inf there
        term = c[i] * g[i] * overlap[i]
        total += term if g[i] != 0.0 else 0.0
    return total


@compiled
def refresh_overlaps(group, history):
    """overlap[kind, j] = x(s_j).x(s) = sum over classes of weight^2 x matching tilings."""
    cw2, overlap, count = group.cw2, group.overlap, history.matches
    bias, singles, pairs = count[0], count[1], count[2]
    for kind in range(cw2.shape[0]):  # a row per kind of class weights, not per learner
        w_bias, w_single, w_pair = cw2[kind, 0], cw2[kind, 1], cw2[kind, 2]
        row = overlap[kind]
        for slot in range(row.shape[0]):
            row[slot] = w_bias * bias[slot] + w_single * singles[slot] + w_pair * pairs[slot]


@compiled
def move_to(history, t, idx, m):
    """Store the state of step t+1 (active features ``idx``, reached by changing the m
    positions ``changed[:m]``, ascending, from the features ``old[:m]``), log its tile
    changes and make every stored state's match counts refer to it.

    A pair tiling matches where both its variables' tiles match, so the pair count is
    sum_{i<j} m_i m_j over the per-variable counts m_i: only the changed single
    positions are looked up in the stored states, not the many pairs they drag along.
    Returns where the run of changes starts in the log and how many are at singles."""
    ring_idx, ring_single, count, var_count, sizes = (history.ring_idx, history.ring_single, history.matches,
                                                      history.var_count, history.sizes)
    changed, old, ev_old, ev_new = history.changed, history.old, history.ev_old, history.ev_new
    ev_start, ev_n, ev_singles, ev_next = history.ev_start, history.ev_n, history.ev_singles, history.ev_next
    ring = ring_idx.shape[0]
    slot_t = t % ring
    start = ev_next[0]
    if start + m > ev_old.shape[0]:
        start = 0
    for q in range(m):
        ev_old[start + q] = old[q]
        ev_new[start + q] = idx[changed[q]]
    ev_start[slot_t] = start
    ev_n[slot_t] = m
    ev_next[0] = start + m
    n_vars = var_count.shape[0]
    k = sizes[1] // n_vars
    n01 = sizes[0] + sizes[1]
    n_singles = 0
    while n_singles < m and changed[n_singles] < n01:
        p = changed[n_singles]
        was = old[n_singles]
        new = idx[p]
        row = (p - sizes[0]) // k
        # over all columns at once: a stale column's counts are reset before use
        sp = p - sizes[0]
        for slot in range(ring):
            f = ring_single[sp, slot]
            var_count[row, slot] += (1 if f == new else 0) - (1 if f == was else 0)
        n_singles += 1
    ev_singles[slot_t] = n_singles
    if m > 0:
        # singles sum_i m_i, pairs ((sum_i m_i)^2 - sum_i m_i^2) / 2: whole numbers, exact as
        # floats; variable by variable, so that the loops over the stored states vectorize.
        # Rows by index, not as views: views made in a branch keep numba counting references
        for slot in range(ring):
            count[1, slot] = 0.0
            count[2, slot] = 0.0  # the squares' sum, until the last loop
        for i in range(n_vars):
            for slot in range(ring):
                c = float(var_count[i, slot])
                count[1, slot] += c
                count[2, slot] += c * c
        for slot in range(ring):
            count[2, slot] = (count[1, slot] * count[1, slot] - count[2, slot]) * 0.5
    nxt = (t + 1) % ring
    store_state(ring_idx, ring_single, sizes, nxt, idx)
    # the new state matches itself everywhere (it is the current state from now on)
    start_column(count, var_count, sizes, nxt)
    return start, n_singles


@compiled
def start_history(history, idx):
    """The first state (active features ``idx``) as the history's column 0, matching itself."""
    store_state(history.ring_idx, history.ring_single, history.sizes, 0, idx)
    start_column(history.matches, history.var_count, history.sizes, 0)


@inlined
def store_state(ring_idx, ring_single, sizes, slot, idx):
    """Keep the active features ``idx`` as the stored state of column ``slot``."""
    for p in range(idx.shape[0]):
        ring_idx[slot, p] = idx[p]
    singles = idx[sizes[0]:sizes[0] + ring_single.shape[0]]
    for q in range(singles.shape[0]):
        ring_single[q, slot] = singles[q]


@inlined
def start_column(count, var_count, sizes, slot):
    """The counts of the state in column ``slot`` when it is the current state: all match."""
    for cls in range(3):
        count[cls, slot] = sizes[cls]
    for i in range(var_count.shape[0]):
        var_count[i, slot] = sizes[1] // var_count.shape[0]


@inlined
def step_group(group, t, g, step):
    """Push v_t = g_k x(s_t) (its features are the history's column t) and apply
    w_k += step_k z_t, by adding step_k lambda^(t-j) to the c of each vector j in the trace."""
    ring_g, ring_c, pw = group.ring_g, group.ring_c, group.pw
    ring = ring_g.shape[1]
    length = pw.shape[0]
    slot = t % ring
    first = max(t - length + 1, 0)
    a, a_end, b_end = ring_runs(first, t, ring)
    decay = pw[length - (t - first + 1):]  # lambda^(t-j) for j = first..t
    split = a_end - a
    for k in range(ring_g.shape[0]):
        ring_g[k, slot] = g[k]
        ring_c[k, slot] = 0.0
        add_decayed(ring_c[k, a:a_end], decay[:split], step[k])
        add_decayed(ring_c[k, :b_end], decay[split:], step[k])


@inlined
def add_decayed(c, decay, step):
    for i in range(c.shape[0]):
        c[i] += step * decay[i]


@compiled
def commit_group(group, history, t):
    """Write the vectors done[0]+1 .. t-L+1 (their L steps over) into w, by telescoping.

    Each learner's additions come in the order of the logged changes; learners write
    disjoint entries.  Two neighbouring learners are written together (their weights of a
    feature sit side by side: one vector operation for both); the one of the two with nothing
    to add then adds 0.0, which leaves every weight as it was (none is ever -0.0: they start
    at +0.0 or a nonzero value, and a sum is -0.0 only of two -0.0)."""
    w, cw, ring_g, ring_c, done = group.w, group.cw, group.ring_g, group.ring_c, group.done
    sizes, ring_idx, ev_old, ev_new = history.sizes, history.ring_idx, history.ev_old, history.ev_new
    ev_start, ev_n, ev_singles = history.ev_start, history.ev_n, history.ev_singles
    upto = t - group.pw.shape[0] + 1
    # no early return when upto < first (nothing is pushed then): with one, numba counts
    # every array argument, on each call, by atomic operations
    first = done[0] + 1
    ring = ring_g.shape[1]
    last_slot = upto % ring
    last = ring_idx[last_slot]
    n = w.shape[1]
    for k in range(0, n, 2):
        pair = k + 1 < n
        # an unchosen type's learner has nothing to write (and its c may be inf where g is 0)
        on_a = any_pushed(ring_g, k, first, upto)
        on_b = pair and any_pushed(ring_g, k + 1, first, upto)
        if not (on_a or on_b):
            continue
        run_a = run_b = 0.0
        s = first % ring
        for _ in range(first, upto):
            if on_a:
                run_a += ring_c[k, s] * ring_g[k, s]
            if on_b:
                run_b += ring_c[k + 1, s] * ring_g[k + 1, s]
            if run_a != 0.0 or run_b != 0.0:
                # positions unsigned: numba tests a signed index for Python's a[-1]
                start = np.uint64(ev_start[s])
                singles_end = start + np.uint64(ev_singles[s])
                end = start + np.uint64(ev_n[s])
                if pair:
                    telescope_pair(w, k, ev_old, ev_new, start, singles_end, run_a * cw[k, 1], run_b * cw[k + 1, 1])
                    telescope_pair(w, k, ev_old, ev_new, singles_end, end, run_a * cw[k, 2], run_b * cw[k + 1, 2])
                else:
                    telescope(w, k, ev_old, ev_new, start, singles_end, run_a * cw[k, 1])
                    telescope(w, k, ev_old, ev_new, singles_end, end, run_a * cw[k, 2])
            s = s + 1 if s + 1 < ring else 0
        if on_a:
            run_a += ring_c[k, last_slot] * ring_g[k, last_slot]
        if on_b:
            run_b += ring_c[k + 1, last_slot] * ring_g[k + 1, last_slot]
        start = np.uint64(0)
        for cls in range(3):
            end = start + np.uint64(sizes[cls])
            if pair:
                add_to_pair(w, k, last, start, end, run_a * cw[k, cls], run_b * cw[k + 1, cls])
            else:
                add_to(w, k, last, start, end, run_a * cw[k, cls])
            start = end
    done[0] = max(done[0], upto)


@compiled
def any_pushed(ring_g, k, first, last):
    """Whether learner k pushed a vector with g != 0 at any step first..last."""
    ring = ring_g.shape[1]
    s = first % ring
    for _ in range(first, last + 1):
        if ring_g[k, s] != 0.0:
            return True
        s = s + 1 if s + 1 < ring else 0
    return False


@compiled
def telescope(w, k, old, new, start, end, add):
    """Learner k's share of the run of changes start..end: ``add`` to each old tile, ``-add``
    to each new one."""
    for q in range(start, end):
        w[old[q], k] += add
        w[new[q], k] -= add


@inlined
def telescope_pair(w, k, old, new, start, end, add_a, add_b):
    """``telescope`` for learners k and k + 1 at once."""
    for q in range(start, end):
        o, f = old[q], new[q]
        w[o, k] += add_a
        w[o, k + 1] += add_b
        w[f, k] -= add_a
        w[f, k + 1] -= add_b


@compiled
def add_to(w, k, features, start, end, add):
    for q in range(start, end):
        w[features[q], k] += add


@inlined
def add_to_pair(w, k, features, start, end, add_a, add_b):
    for q in range(start, end):
        f = features[q]
        w[f, k] += add_a
        w[f, k + 1] += add_b
