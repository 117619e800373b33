"""The settings of the trainer's components beside the core: what acts once a run is solved
(the SolvedHold, SolvedGuard and GreedyChecks callbacks) and how a run is carried out.

Holds:
    AFTER_SOLVE -- the stops, the learning rate once solved, the solved guard, the greedy
        checks and the best of them kept (:mod:`taskdecomp.train.callbacks` builds each
        callback from its own settings).
    RUN -- processes, threads, checkpoints, the evaluation's episodes, verify's budget: how
        a run is computed and measured, not what it trains.

Each is registered (:func:`taskdecomp.train.settings.register_setting`) as a TrainConfig
setting: a flag, a grid key, a config.json key. A setting's default leaves its component
out, so a setting added here renames no published run (its identity is its preset and its
overrides).
"""

from __future__ import annotations

from taskdecomp.train.settings import NONNEGATIVE, POSITIVE, Range, Setting, register_setting

__all__ = ["AFTER_SOLVE", "RUN"]

_RATE = Range(0, 1, low_open=True)

AFTER_SOLVE = (
    Setting(
        "solved_learning_rate",
        "float | None",
        None,
        "Adam's learning rate once success has held for solved_hold's or stop_when_solved's "
        "updates, for a run trained on past the hold (ours; default: learning_rate throughout)",
        _RATE,
        "after solve",
    ),
    Setting(
        "solved_hold",
        "int",
        0,
        "updates success >= 0.9 holds before solved_learning_rate or solved_guard takes over "
        "in a run trained to its frames (0: stop_when_solved's, with stop_when_optimal to "
        "train on past it)",
        NONNEGATIVE,
        "after solve",
    ),
    Setting(
        "solved_guard",
        "float",
        0.0,
        "after solved_hold, undo an update whose next rollout has this factor more frames per "
        "ended episode than the last 10 rollouts that passed, or success under 0.9 (ours; 0: "
        "never)",
        NONNEGATIVE,
        "after solve",
    ),
    Setting(
        "guard_forget",
        "bool",
        False,
        "when the solved guard puts a policy back, clear the LSTM's memory of the episodes "
        "in progress, written by the policy undone (ours)",
        None,
        "after solve",
    ),
    Setting(
        "stop_when_solved",
        "int",
        0,
        "stop after success >= 0.9 held this many updates (0: never)",
        NONNEGATIVE,
        "after solve",
    ),
    Setting(
        "stop_when_optimal",
        "float",
        0.0,
        "stop only at a greedy check that succeeds from every start within this factor of "
        "verify's optimum (and after stop_when_solved's hold, if set); needs eval_interval "
        "(0: no such rule)",
        NONNEGATIVE,
        "after solve",
    ),
    Setting(
        "optimal_measure",
        "str",
        "longest",
        "what stop_when_optimal bounds: longest (every start within the factor) or mean (the "
        "mean over the starts, as the table's greedy length / optimum)",
        None,
        "after solve",
    ),
    Setting(
        "eval_interval",
        "int",
        0,
        "updates between greedy checks from every start direction during training, kept in "
        "eval.csv; the best policy is saved as best_model.zip (0: none)",
        NONNEGATIVE,
        "after solve",
    ),
    Setting(
        "keep_best",
        "bool",
        False,
        "the run's policy (model.zip) is the best of its greedy checks if one succeeded from "
        "some start, the last update's last_model.zip (ours; needs eval_interval; default: "
        "the last update's)",
        None,
        "after solve",
    ),
)

RUN = (
    Setting(
        "rollout_workers",
        "int",
        1,
        "processes collecting the rollouts of recurrent-ppo, each stepping a group of the envs "
        "with a copy of the policy (1: all in this one; a run's log depends on the number)",
        Range(1, 64),
    ),
    Setting("save_interval", "int", 10, "updates between checkpoints (Table A2: 10)", POSITIVE),
    Setting(
        "verify_budget",
        "int",
        200_000,
        "states per start direction verify's search may take before training (past it the "
        "run trains anyway, saying so, unless strict_verify)",
        Range(1, 10**8),
    ),
    Setting(
        "strict_verify",
        "bool",
        False,
        "refuse to train when verify cannot prove a solution within verify_budget",
    ),
    Setting("torch_threads", "int", 1, "torch CPU threads (0: torch's default)", Range(0, 256)),
    Setting(
        "update_threads",
        "int",
        0,
        "torch CPU threads of recurrent-ppo's update alone (0: torch_threads)",
        Range(0, 256),
    ),
    Setting(
        "eval_episodes",
        "int",
        20,
        "episodes of each evaluation (greedy, sampled) after training",
        Range(0, 10**5),
    ),
)

register_setting(*AFTER_SOLVE, *RUN)
