"""``taskdecomp run RUN_DIR "command"``: a trained policy carries out a command it may never
have been trained on, in closed loop.

Holds:
    RunRefusedError -- a command refused before anything moves, with the reason.
    run_env -- the env of a run's wrapper stack, its reward core following a given plan
        (training's plan_env, as an any-command run's env_for builds it).
    prepare -- read, plan and check a command on a scene: refused here, or the env reset,
        its plan and verify's optimum.
    run -- the whole: prepare, carry out with the run's policy (or one given), the GIF.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from taskdecomp.errors import TaskdecompError
from taskdecomp.executor.loop import (
    MAX_REPLANS,
    VERIFY_BUDGET,
    Perturbation,
    RunResult,
    execute,
)
from taskdecomp.executor.planning import Command, Optimum, first_plan, optimum_now, read
from taskdecomp.executor.policies import Policy
from taskdecomp.planner.subtasks import SubTask
from taskdecomp.scene import Scene, load_scene

__all__ = ["Prepared", "RunRefusedError", "prepare", "run", "run_env"]

#: the env's own step limit: far past any budget (the executor stops the run itself)
ENV_STEPS = 100_000


class RunRefusedError(TaskdecompError):
    """A command the executor will not start: it does not read on the scene, names what the
    home lacks, is done already, or no plan (or no solution under the shield) exists."""


def run_env(config: Any, scene: Scene, command: Command, subtasks: tuple[SubTask, ...],
            **env_kwargs: Any) -> gym.Env:  # fmt: skip
    """The env a run's policy acts in, as training's evaluation makes it
    (:func:`taskdecomp.train.envs.plan_env`: the reward, its add-ons, the policy's
    observation, the monitor) over ``scene``, its reward core following ``subtasks`` for the
    command, the env's own step limit far past any budget (the loop stops the run)."""
    from taskdecomp.train.envs import plan_env

    return plan_env(config, scene, command.task, subtasks, command.spec, max_steps=ENV_STEPS,
                    **env_kwargs)  # fmt: skip


@dataclass
class Prepared:
    command: Command
    env: gym.Env
    subtasks: tuple[SubTask, ...]
    optimum: Optimum


def prepare(config: Any, scene: Scene, text: str, seed: int = 0, **env_kwargs: Any) -> Prepared:
    """The command read and planned on ``scene``, its env made and reset with ``seed``, and
    verify's optimum of the plan from there.

    Raises:
        RunRefusedError: why the command cannot be done (nothing has moved).
    """
    from taskdecomp.scene.structure import require_structure

    try:
        require_structure(scene)
        command = read(scene, text)
        _, subtasks = first_plan(scene, command)
    except TaskdecompError as error:
        raise RunRefusedError(f"refused before moving: {error}") from None
    if not subtasks:
        raise RunRefusedError(f"refused before moving: '{text}' asks for nothing to do")
    env = run_env(config, scene, command, subtasks, **env_kwargs)
    env.reset(seed=seed)
    from taskdecomp.verify import SceneDFA

    scene_env: Any = env.unwrapped
    best = optimum_now(scene_env, SceneDFA(scene, command.task, command.spec), subtasks,
                       VERIFY_BUDGET)  # fmt: skip
    if isinstance(best, str):
        env.close()
        raise RunRefusedError(f"refused before moving: verify finds no solution: {best}")
    return Prepared(command, env, subtasks, best)


def _recorder(env: gym.Env, images: list, captions: list):
    """``on_step`` of the loop keeping each frame and its caption (the GIF's)."""
    from taskdecomp.experiments.gif import GRID_WIDTH

    scene_env: Any = env.unwrapped
    tile = int(np.clip(GRID_WIDTH // scene_env.width, 8, 32))

    def record(result: RunResult, note: str) -> None:
        images.append(scene_env.get_frame(highlight=True, tile_size=tile))
        core_done = env.get_wrapper_attr("done")
        total = len(env.get_wrapper_attr("subtasks"))
        captions.append(f"command: {result.understood}\nstep {result.steps}   plan "
                        f"{result.replans}   sub-task {min(core_done + 1, total)} of {total}"
                        f"\n{note}")  # fmt: skip

    return record


def _config_of(run_dir: str | Path | None, scene: str | Path | None, oracle: bool):
    """The run folder's TrainConfig; with the oracle and no run folder, the default preset's
    on ``scene`` (the reward and its observation add-ons the loop's env is made with)."""
    from taskdecomp.experiments.runs import RunsError, read_config

    if run_dir is not None and (Path(run_dir) / "config.json").is_file():
        return read_config(Path(run_dir))
    if run_dir is not None:
        raise RunsError(f"{run_dir}: not a run folder (no config.json); give the folder "
                        "`taskdecomp train` printed")  # fmt: skip
    if not oracle:
        raise RunsError("a run folder is needed for a trained policy (only the oracle runs "
                        "without one)")  # fmt: skip
    if scene is None:
        raise RunsError("without a run folder, name the scene (scene=...)")
    from taskdecomp.train.presets import preset_config

    return preset_config(scene=str(scene))


def run(
    run_dir: str | Path | None,
    command: str,
    scene: str | Path | None = None,
    seed: int = 0,
    perturb: int | Perturbation | None = None,
    gif: str | Path | None = None,
    max_replans: int = MAX_REPLANS,
    policy: Policy | str | None = None,
) -> RunResult:
    """Carry out ``command`` in closed loop on the run's scene (or ``scene``), the agent's
    start direction drawn by ``seed`` where the scene says random; ``perturb``: the seed of
    one change of the world at a random step, or a :class:`Perturbation`; ``gif``: write the run
    there. ``policy``: None, the trained policy of ``run_dir`` (:func:`load_policy`);
    ``"oracle"``, the simulator's shortest moves (:class:`OraclePolicy`; ``run_dir`` may
    then be None, the default preset's reward and observation on ``scene``); or any
    :class:`Policy`.

    Raises:
        RunRefusedError: the command cannot be read or planned on the home; nothing moved.
        RunsError / TaskdecompError: ``run_dir`` is not a run, or its policy cannot be
            loaded; nothing moved.
    """
    from taskdecomp.executor.policies import OraclePolicy, load_policy

    if isinstance(policy, str) and policy != "oracle":
        raise RunRefusedError(f"policy must be 'oracle', None or a Policy, got {policy!r}")
    config = _config_of(run_dir, scene, policy is not None)
    home = load_scene(scene if scene is not None else config.scene)
    ready = prepare(config, home, command, seed)
    try:
        if policy == "oracle":
            policy = OraclePolicy()
        elif policy is None:
            assert run_dir is not None  # _config_of asked for it
            policy = load_policy(run_dir, ready.env)
        assert not isinstance(policy, str)
        images: list = []
        captions: list[str] = []
        record = _recorder(ready.env, images, captions) if gif is not None else None
        chance = Perturbation(perturb) if isinstance(perturb, int) else perturb
        result = execute(ready.env, policy, ready.command, ready.optimum, chance,
                         max_replans, record)  # fmt: skip
    finally:
        ready.env.close()
    if gif is not None:
        from taskdecomp.experiments.gif import write_gif
        from taskdecomp.files import write_atomically

        verdict = "success" if result.success else "no success"
        comment = f"{result.understood}; {result.steps} steps; {verdict}; {result.replans} re-plans"
        write_atomically(Path(gif), lambda tmp: write_gif(tmp, images, captions, comment))
    return result
