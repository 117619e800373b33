"""The executor: a policy carries out any command, sub-task by sub-task, in closed loop
(``taskdecomp run RUN_DIR "command"``, :func:`taskdecomp.run`).

The command is read and planned on the home, refused before anything moves when it cannot
be done; each sub-task is watched with a step budget from verify's optimum, and a sub-task
that spends its budget, or a world that is not what the plan expected, is planned again
from the state the simulator reports.
"""

from taskdecomp.executor.api import RunRefusedError, run
from taskdecomp.executor.loop import Perturbation, RunResult, StageTrace, budget_of
from taskdecomp.executor.policies import (
    OraclePolicy,
    Policy,
    RandomPolicy,
    TrainedPolicy,
    load_policy,
)

__all__ = [
    "OraclePolicy",
    "Perturbation",
    "Policy",
    "RandomPolicy",
    "RunRefusedError",
    "RunResult",
    "StageTrace",
    "TrainedPolicy",
    "budget_of",
    "load_policy",
    "run",
]
