"""mlsweep's engine: environments, tile coding, agents, trials and statistics (no I/O)."""

from core.compile_cache import use_versioned_cache

use_versioned_cache()  # before any compiled function is defined

from core.errors import ParameterError  # noqa: E402
from core.trial import RESULTS_VERSION, TrialResult, run_trial  # noqa: E402

__all__ = ["RESULTS_VERSION", "ParameterError", "TrialResult", "run_trial"]
