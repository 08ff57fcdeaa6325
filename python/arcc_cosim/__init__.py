"""arcc_cosim: parameter studies and Monte Carlo samples of arcc-cosim systems on Dask.

Every case is one Dask task running one `arcc run` subprocess; `Study.run` returns a pandas
DataFrame with one row per case. See docs/dask.md in the repository.
"""
from .cases import StudyError
from .runner import RunSettings, WorkerEnvironmentError, run_case
from .sampling import SPECS as DISTRIBUTIONS
from .study import Study

__all__ = ["Study", "StudyError", "RunSettings", "WorkerEnvironmentError", "run_case",
           "DISTRIBUTIONS"]
__version__ = "0.1.0"
