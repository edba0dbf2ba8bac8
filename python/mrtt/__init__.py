"""Assigning robots with actions to track targets, with the speed of the C++ library mrtt.

One planning step is an :class:`Instance`; :func:`solve` assigns teams of robots with actions
to its targets, :func:`quality_table` gives the underlying w(S, j) as numpy arrays,
:func:`simulate` runs the closed tracking loop (:func:`simulate_trials` over many seeds) and
:func:`compare` the paper's Monte-Carlo
comparison. Bad input raises ValueError with the message the ``mrtt`` CLI prints; a request
above a limit raises :class:`LimitExceeded` (a ValueError), a file that cannot be read or
written OSError (FileNotFoundError, FileExistsError, ...), a solver failure :class:`SolverError`.
"""

from __future__ import annotations

import enum
import sys
from typing import TYPE_CHECKING, Any

# The extension returns numpy arrays: without numpy, fail here, saying what to install.
try:
    import numpy  # noqa: F401
except ImportError as missing:
    raise ImportError(
        f"mrtt needs numpy, which {sys.executable} cannot import ({missing}): install it for this "
        f"interpreter with `{sys.executable} -m pip install numpy`, or use /usr/bin/python3 with "
        "Debian's python3-numpy"
    ) from missing

from ._mrtt import (
    Attack,
    Backup,
    Instance,
    LimitExceeded,
    NetworkReport,
    QualityTable,
    Result,
    RobotPlanner,
    Robustness,
    Simulation,
    SolverError,
    TeamAssignment,
    Tracker,
    Tracks,
    __version__,
    compare,
    greedy_attack,
    quality_table,
    random_instance,
    robust_value,
    simulate,
    simulate_trials,
    solve,
)

if TYPE_CHECKING:
    import pandas

__all__ = [
    "Attack",
    "Backup",
    "Instance",
    "LimitExceeded",
    "NetworkReport",
    "QualityTable",
    "Result",
    "RobotPlanner",
    "RobotStatus",
    "Robustness",
    "Simulation",
    "SolverError",
    "TeamAssignment",
    "Tracker",
    "Tracks",
    "__version__",
    "compare",
    "compare_frame",
    "greedy_attack",
    "quality_table",
    "random_instance",
    "robust_value",
    "simulate",
    "simulate_trials",
    "solve",
]


class RobotStatus(enum.IntEnum):
    """The codes of :attr:`Simulation.status`."""

    ASSIGNED = 0  #: in a team: executed its planned action and measured its target
    IDLE = 1  #: in no team: executed its best single-robot action
    FAILED = 2  #: down: did not move, measure or plan


def compare_frame(**options: Any) -> pandas.DataFrame:
    """:func:`compare` (same keyword options) as a pandas DataFrame, one row per result.

    pandas is not a dependency of mrtt: this raises ImportError when it is not installed.
    """
    try:
        import pandas
    except ImportError as error:
        raise ImportError(
            "mrtt.compare_frame needs pandas (Debian: python3-pandas); "
            "mrtt.compare returns the same rows as dicts"
        ) from error
    return pandas.DataFrame(
        compare(**options),
        columns=["targets", "trial", "algorithm", "value", "seconds", "status", "note"],
    )
