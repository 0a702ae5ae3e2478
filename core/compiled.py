"""How core's array loops are compiled: the numba options the modules share.

numba counts references to arrays with atomic operations (~20 cycles each), and drops a
function's counting of its array arguments only where its pruning pass can follow every
path through the function.  With Python's error model every ``%``, ``//`` and division
adds a path (a ``ZeroDivisionError``); so do an early return, a view made in a branch,
and a call to a compiled function that LLVM does not inline.  Together they cost a trial
about 90 atomic operations per step, a third of its time.  So these loops are compiled with
NumPy's error model -- the same results wherever the divisor is not zero, and every divisor
here is a count or a validated parameter (a ring size, a number of offsets or of types) --
and written with one return, views made outside branches, and callees that take arrays
inlined (``inlined``) -- by numba, not left to LLVM, whose choice depends on the CPU (on an
AMD znver3 it kept four small helpers of ``core.traces`` as calls, which brought the counting
back). The per-step helpers that take a learner group and run several times a step
(``add_pending``, ``moved_committed_values``, ``step_group``) are inlined into the loop too: a group
of eight arrays passed to a call cost more than their short loops (8 % of a step's instructions;
4-12 % faster on the mountain car sweeps); ``committed_values`` and ``tile_cells`` inlined brought the
counting back, the others saved nothing; ``commit_group``'s ``telescope_pair`` and ``add_to_pair``
left to LLVM stayed calls and brought back 24 operations a commit.  A field of a NamedTuple of
arrays first read inside a branch counts too: read them at the top (``core/thesis_code/learners.py``).
``bench/count_core.py`` counts the operations per step.
"""

from numba import njit

compiled = njit(cache=True, error_model="numpy")
# compiled in this process only, never cached: numba keeps every specialisation of a function in
# one index per cache, and a process that cannot import the class of one of them cannot read any
in_process = njit(error_model="numpy")
# compiled into each caller, at numba's level
inlined = njit(cache=True, error_model="numpy", inline="always")
