"""mlsweep's engine: environments, tile coding, agents, trials and statistics (no I/O)."""

from core.errors import ParameterError
from core.trial import TrialResult, run_trial

__all__ = ["ParameterError", "TrialResult", "run_trial"]
