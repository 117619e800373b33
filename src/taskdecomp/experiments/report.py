"""The report of an experiment: task, plan, sub-tasks, verify's result, table, plots, a GIF.

Holds:
    build_report -- from a runs folder to ``report.md`` with its pictures, written to a new
        folder whose files replace an old report's only when whole; runs with a damaged
        file are left out, named.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import zipfile
from collections.abc import Callable
from pathlib import Path

from taskdecomp.experiments.aggregate import collect
from taskdecomp.experiments.gif import rollout_gif
from taskdecomp.experiments.headline import headline_markdown, near_optimal_runs
from taskdecomp.experiments.intervals import (
    PAIR_REPS,
    REPS,
    plot_profiles,
    score_table,
)
from taskdecomp.experiments.kept import NEAR
from taskdecomp.experiments.plots import plot_checks, plot_curves
from taskdecomp.experiments.runs import identity_key
from taskdecomp.experiments.scaling import plot_scaling
from taskdecomp.experiments.stability import HOLD
from taskdecomp.experiments.tables import report_tables
from taskdecomp.outputs import REPORT_FILES, Outputs, report_folder_state
from taskdecomp.problem import Problem, problem_of_run

__all__ = ["REPORT_VERIFY_BUDGET", "build_report"]

#: states per verify search in a report's task section
REPORT_VERIFY_BUDGET = 100_000


def _scene_section(problem: Problem) -> list[str]:
    from taskdecomp.verify import verify

    scene, task = problem.scene, problem.task
    # the report's checks are for reading: a house whose goal-alone optimum needs millions of
    # states says "not proven" here rather than holding the report for minutes
    report = verify(scene, task, problem.subtasks, problem.commands, spec=problem.spec,
                    budget=REPORT_VERIFY_BUDGET)  # fmt: skip
    plan = problem
    mission = f"`{problem.spec.text}`" if problem.spec is not None else task.mission
    lines = [f"### {scene.name}: {mission}", ""]
    verdict = "optimal" if problem.optimal else "not optimal"
    source = "A*, proven shortest" if problem.planner == "optimal" else f"Q-learning {verdict}"
    lines.append(
        f"Plan ({len(plan.commands)} commands, {source}): " + ", ".join(plan.commands) + "."
    )
    lines.append("")
    lines.append(
        "Sub-tasks: " + "; ".join(f"{i}. {s.text}" for i, s in enumerate(plan.subtasks, 1)) + "."
    )
    lines.append("")
    for check in report.checks:
        lines.append(f"- {check.line()}")
    lengths = [ours.length for ours, _ in report.optimum.values() if ours]
    free = [f.length for _, f in report.optimum.values() if f]
    if lengths:
        best = min((ours for ours, _ in report.optimum.values() if ours), key=lambda s: s.length)
        returns = report.returns(best)
        lines.append(
            f"- optimum with the sub-tasks: {min(lengths)}-{max(lengths)} actions (best dense "
            f"return {returns['dense']:.1f}, sparse {returns['sparse']:.1f}); the goal alone: "
            + (f"{min(free)}-{max(free)}" if free else _unproven(report))
        )  # fmt: skip
    lines.append("")
    return lines


def _unproven(report) -> str:
    text = f"not proven within {REPORT_VERIFY_BUDGET:,} states"
    bounds = list(report.goal_alone_bounds.values())
    if bounds:
        lower = min(b[0] for b in bounds)
        uppers = [b[1] for b in bounds if b[1] is not None]
        text += f" (at least {lower}" + (f", at most {max(uppers)})" if uppers else ")")
    return text


def _gif(records, path: Path, skipped: list[str], agent: str | None = None):
    """The GIF of a dense run's greedy policy and its episode: the run whose identity key is
    ``agent`` if it has a model, else a near-optimal greedy one first, then the running
    example (medium), the paper's dense reward before the variants; a model that cannot be
    read is noted in ``skipped`` and passed over. (None, None) where no run has one."""
    dense = [r for r in records if r.config.reward == "dense" and (r.path / "model.zip").is_file()]
    dense.sort(key=lambda r: (identity_key(r.config) != agent, not near_optimal_runs([r]),
                              r.config.scene_label != "medium", r.config.reward_label != "dense",
                              r.config.seed))  # fmt: skip
    if not dense:
        return None, None
    from taskdecomp.train.checkpoint import CheckpointError  # torch: only with a model

    for record in dense:
        try:
            episode = rollout_gif(record.path, path)
        except (OSError, ValueError, KeyError, RuntimeError, zipfile.BadZipFile,
                CheckpointError) as error:  # fmt: skip
            path.unlink(missing_ok=True)
            skipped.append(f"{record.path / 'model.zip'}: not a readable model ({error})")
            continue
        return record, episode
    return None, None


def build_report(
    runs_dir: str | Path,
    out_dir: str | Path,
    title: str = "taskdecomp experiment",
    agent: str | None = None,
    force: bool = False,
    say: Callable[[str], None] = print,
) -> Path:
    """Write the report of the runs in ``runs_dir`` into ``out_dir``: a new folder, an
    empty one or a report's (its report files replaced once the new ones are whole, stale
    ones removed); any other folder only with ``force`` (the report's files written into
    it, nothing else touched). A run with a damaged file is left out, ``say`` naming it.
    Its GIF shows the run whose identity key is ``agent`` (else the best greedy policy of a
    dense run)."""
    runs_dir, out_dir = Path(runs_dir), Path(out_dir)
    Outputs(force, [("RUNS_DIR", runs_dir)]).report_folder(out_dir, "report folder")
    skipped: list[str] = []
    records = collect(runs_dir, skipped)
    if not records:
        from taskdecomp.errors import TaskdecompError

        raise TaskdecompError(
            f"{runs_dir}: no runs (folders with config.json and log.csv) to report on"
            + (f" ({len(skipped)} left out: damaged; {skipped[0]})" if skipped else "")
        )
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out_dir.parent, prefix=f".{out_dir.name}."))
    try:
        problems_of_runs = [problem_of_run(r.path, r.config) for r in records]
        tables = report_tables(records, problems_of_runs)
        for name, text in tables.files.items():
            (tmp / name).write_text(text)
        lines = [f"# {title}", "", f"Runs: `{runs_dir}` ({len(records)} runs).", ""]
        headline = headline_markdown(records)
        if headline:
            lines += [
                "## The greedy policy against the optimum", "",
                "Per variant: the runs whose greedy (argmax) policy succeeds in every "
                "evaluation episode with its mean episode within 1.1x of verify's optimum, "
                "the greedy success and length over the optimum (the means over runs), and "
                "beside them the paper's frames to solve, which reads the training's sampled "
                "episodes: a run reaches it even where its greedy policy fails.", "",
                headline, "",
            ]  # fmt: skip
        lines += ["## Frames to solve", "", tables.text("table.md"), ""]
        lines += [
            "Frames to solve: the frames of the first update after which the success rate of the "
            "episodes ending in every later update stays at or above 0.9 (never: not within the "
            "run). Length / optimum: the successful episodes of the run's policy (model.zip), "
            "greedy (argmax) and sampled, over verify's optimum for the same start direction.",
            "",
        ]
        for column, name, label, bounds in (
            ("return_mean", "return", "mean return", None),
            ("success_rate", "success", "success rate", (0.0, 1.0)),
        ):
            if plot_curves(records, column, tmp / f"{name}.png", label, bounds):
                lines += [f"![{label}]({name}.png)", ""]
            else:
                lines += [f"No run logged a {label} yet: no plot of it.", ""]
        if "aggregate.md" in tables.files:
            plot_profiles(score_table(tables.table), tmp / "profile.png")
            lines += [
                "## Aggregates with their uncertainty", "",
                "Each run's score is its solve speed, 1 - frames to solve / frames budget (0: "
                "never solved); over the runs of a variant on its scenes, rliable's "
                "interquartile mean with a 95% stratified-bootstrap confidence interval "
                f"({REPS:,} resamples, seeded), and the probability that a run of each variant "
                f"beats one of the first ({PAIR_REPS} resamples). Variants that ran on other "
                "scenes are not comparable by these numbers.", "",
                tables.text("aggregate.md"), "",
                "Performance profiles: the fraction of a variant's runs whose score passes "
                "each threshold (band: 95% bootstrap interval).", "",
                "![performance profiles](profile.png)", "",
            ]  # fmt: skip
        if "scaling.md" in tables.files:
            plot_scaling(tables.points, tmp / "scaling.png")
            lines += [
                "## Frames to solve as the task grows", "",
                "Per scene and variant: the rooms, the plan (commands) and verify's optimum "
                "with the sub-tasks (actions, the mean over start directions); the runs "
                "solved, the median frames and wall-clock seconds to solve over those that "
                "solved, the median run's seconds to its end, the greedy episodes over the "
                "optimum. Then per variant, over its solved runs: a least-squares line of "
                "frames to solve against the optimum (frames per action) and the growth "
                "exponent (the slope of log frames against log optimum; 1 is linear). Runs "
                "that never solved are left out of the fits: with them the growth is "
                "steeper.", "",
                tables.text("scaling.md"), "",
                "![frames to solve as the task grows](scaling.png)", "",
            ]  # fmt: skip
        if "stability.md" in tables.files:
            lines += [
                "## Stable once solved", "",
                f"The solve: the first update from which success held 0.9 for {HOLD} updates "
                "(the studies' stop rule); then how many of the later updates with episodes "
                "fell below 0.9, the lowest success among them, the first fall, and the "
                "frames the run trained (a run stopped at its hold has no later updates).", "",
                tables.text("stability.md"), "",
            ]  # fmt: skip
            if "undone.md" in tables.files:
                lines += [
                    "The solved guard's runs (`undone.md`): the updates it undid, the longest "
                    "run of them one after another, and the updates at which a policy put "
                    "back was trained on again (released).", "",
                    tables.text("undone.md"), "",
                ]  # fmt: skip
        if any(r.checks for r in records):
            if plot_checks(records, tmp / "greedy.png"):
                lines += [
                    "The greedy checks (eval.csv) of the runs that made them: the mean (left) "
                    "and the longest (right) greedy episode over the starts, over verify's "
                    "optimum, where every start succeeded (a gap: some start failed or ran "
                    "past twice its optimum); a cross at each run's last check; dashed: 1.1.",
                    "",
                    "![greedy checks](greedy.png)",
                    "",
                ]
            else:
                lines += [
                    "No greedy check (eval.csv) succeeded from every start: no plot of the "
                    "checks (it would be empty).", "",
                ]  # fmt: skip
        if "kept.md" in tables.files:
            lines += [
                "## The policy kept: the best greedy check", "",
                "Runs that keep their best greedy check as their policy (keep_best): the "
                "check kept, and the greedy evaluation of the policy kept (model.zip) and of "
                "the last update's (last_model.zip): the success rate and the mean greedy "
                "episode over verify's optimum; then per variant, the runs whose greedy "
                f"policy succeeds from every start with the mean within {NEAR}x.", "",
                tables.text("kept.md"), "",
            ]  # fmt: skip
        shown, episode = _gif(records, tmp / "agent.gif", skipped, agent)
        if shown is not None:
            lines += [
                f"A greedy episode of `{shown.path.name}` ({episode.steps} steps, "
                f"{episode.ended}; each frame captioned with the mission, the step, the "
                "sub-task and the reward):",
                "",
                "![agent](agent.gif)",
                "",
            ]
        lines += ["## Task, plan, sub-tasks and verify", ""]
        problems: dict[tuple, Problem] = {}
        for problem in problems_of_runs:
            mission = problem.spec.text if problem.spec is not None else problem.task.mission
            key = (problem.scene_ref, mission, problem.subtasks)
            problems.setdefault(key, problem)
        for key in sorted(problems, key=lambda k: (k[0], k[1])):
            lines += _scene_section(problems[key])
        if skipped:
            lines += ["## Left out", ""] + [f"- {note}" for note in skipped] + [""]
        (tmp / "report.md").write_text("\n".join(lines) + "\n")
        tmp.chmod(0o755)  # mkdtemp makes it private; a report is for reading
        _put_in_place(tmp, out_dir)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for note in skipped:
        say(f"left out of the report: {note}")
    return out_dir / "report.md"


def _put_in_place(tmp: Path, out_dir: Path) -> None:
    """The whole new report in ``tmp`` becomes ``out_dir``: renamed there if there is no
    such folder, else file by file (each rename atomic), report.md last; an old report's
    files the new one lacks are removed, nothing else."""
    state = report_folder_state(out_dir)
    if state == "new":
        os.replace(tmp, out_dir)
        return
    made = {p.name for p in tmp.iterdir()}
    for name in sorted(made - {"report.md"}) + ["report.md"]:
        os.replace(tmp / name, out_dir / name)
    if state == "report":
        for name in REPORT_FILES - made:
            (out_dir / name).unlink(missing_ok=True)
