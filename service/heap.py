"""The garbage collector of a long-lived process (the API's, a dispatcher's)."""

import gc


def settle_heap() -> None:
    """Collect once, and leave what survives out of every later collection (``gc.freeze``): the
    objects a process made to start (its modules, Ray's, the app's: 150,000-230,000) live as long
    as it does, and each full collection walked them all, 100-320 ms with the GIL held, some
    seconds apart while a sweep runs or readers come: nothing stored or sent, no request answered
    meanwhile.  After the freeze they take a few milliseconds."""
    gc.collect()
    gc.freeze()
