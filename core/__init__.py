"""mlsweep's engine: environments, tile coding, agents, trials and statistics (no I/O)."""

from core.errors import ParameterError
from core.trial import RESULTS_VERSION, TrialResult, run_trial

__all__ = ["RESULTS_VERSION", "ParameterError", "TrialResult", "run_trial"]
