"""The report of an experiment: task, plan, sub-tasks, verify's result, table, plots, a GIF.

Holds:
    build_report -- from a runs folder to ``report.md`` with its pictures, written to a new
        folder that replaces the old one only when whole.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path

from taskdecomp.experiments.aggregate import collect, markdown_table, summarize
from taskdecomp.experiments.plots import plot_checks, plot_curves, rollout_gif

__all__ = ["build_report"]


def _scene_section(scene_name: str) -> list[str]:
    from taskdecomp.planner import make_plan
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task
    from taskdecomp.verify import verify

    scene = load_scene(scene_name)
    task = default_task(scene)
    plan = make_plan(scene, [task])
    report = verify(scene, task, plan.subtasks, plan.commands)
    lines = [f"### {scene.name}: {task.mission}", ""]
    verdict = "optimal" if plan.optimal else "not optimal"
    lines.append(
        f"Plan ({len(plan.commands)} commands, Q-learning {verdict}): "
        + ", ".join(plan.commands)
        + "."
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
        best = min(report.optimum.values(), key=lambda pair: pair[0].length if pair[0] else 1e9)[0]
        returns = report.returns(best)
        lines.append(
            f"- optimum with the sub-tasks: {min(lengths)}-{max(lengths)} actions (best dense "
            f"return {returns['dense']:.1f}, sparse {returns['sparse']:.1f}); the goal alone: "
            f"{min(free)}-{max(free)}"
        )
    lines.append("")
    return lines


def build_report(
    runs_dir: str | Path, out_dir: str | Path, title: str = "taskdecomp experiment"
) -> Path:
    runs_dir, out_dir = Path(runs_dir), Path(out_dir)
    records = collect(runs_dir)
    if not records:
        from taskdecomp.errors import TaskdecompError

        raise TaskdecompError(
            f"{runs_dir}: no runs (folders with config.json and log.csv) to report on"
        )
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=out_dir.parent, prefix=f".{out_dir.name}."))
    try:
        table = summarize(records)
        plot_curves(records, "return_mean", tmp / "return.png", "mean return")
        plot_curves(records, "success_rate", tmp / "success.png", "success rate")
        (tmp / "table.md").write_text(markdown_table(table) + "\n")
        (tmp / "table.json").write_text(json.dumps(table, indent=2, default=str))
        lines = [f"# {title}", "", f"Runs: `{runs_dir}` ({len(records)} runs).", ""]
        lines += ["## Frames to solve", "", markdown_table(table), ""]
        lines += [
            "Frames to solve: the frames of the first update after which the success rate of the "
            "episodes ending in every later update stays at or above 0.9 (never: not within the "
            "run). Length / optimum: the successful episodes of the trained policy, greedy "
            "(argmax) and sampled, over verify's optimum for the same start direction.",
            "",
            "![mean return](return.png)",
            "",
            "![success rate](success.png)",
            "",
        ]
        if any(r.checks for r in records):
            plot_checks(records, tmp / "greedy.png")
            lines += [
                "The greedy checks (eval.csv) of the runs that made them: the mean (top) and "
                "the longest (bottom) greedy episode over the starts, over verify's optimum, "
                "where every start succeeded (a gap: some start failed or ran past twice its "
                "optimum); a cross at each run's last check; dashed: 1.1.",
                "",
                "![greedy checks](greedy.png)",
                "",
            ]
        dense = [
            r for r in records if r.config.reward == "dense" and (r.path / "model.zip").is_file()
        ]
        # the running example first, the paper's dense reward before our variants
        dense.sort(
            key=lambda r: (r.config.scene_label != "medium", r.config.reward_label != "dense")
        )
        if dense:
            rollout_gif(dense[0].path, tmp / "agent.gif")
            lines += [
                f"A sampled episode of `{dense[0].config.run_name}`:",
                "",
                "![agent](agent.gif)",
                "",
            ]
        lines += ["## Task, plan, sub-tasks and verify", ""]
        for scene in sorted({r.config.scene for r in records}):
            lines += _scene_section(scene)
        (tmp / "report.md").write_text("\n".join(lines) + "\n")
        tmp.chmod(0o755)  # mkdtemp makes it private; a report is for reading
        if out_dir.exists():
            shutil.rmtree(out_dir)
        os.replace(tmp, out_dir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out_dir / "report.md"
