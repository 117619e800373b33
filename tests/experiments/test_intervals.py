"""rliable's aggregates in the report: solve speed, IQM with its interval, probability of
improvement, performance profiles; seeded, so the same runs give the same numbers."""

from __future__ import annotations

import numpy as np

from taskdecomp.experiments.intervals import (
    aggregate_markdown,
    improvements,
    intervals,
    profiles,
    score_table,
    solve_speed,
)


def _table():
    rows = []
    for scene in ("medium", "hard"):
        rows.append({"scene": scene, "reward": "dense", "max_frames": 100_000,
                     "frames_to_solve": [50_000, 60_000, None]})  # fmt: skip
        rows.append({"scene": scene, "reward": "dense-nav", "max_frames": 100_000,
                     "frames_to_solve": [10_000, 20_000, 30_000]})  # fmt: skip
    return rows


def test_solve_speed_is_one_minus_the_fraction_of_the_budget():
    assert solve_speed(25_000, 100_000) == 0.75
    assert solve_speed(None, 100_000) == 0.0
    assert solve_speed(10, 0) == 0.0


def test_intervals_contain_their_point_and_repeat():
    scores = score_table(_table())
    assert scores["dense"][0] == ["medium", "hard"] and scores["dense"][1].shape == (3, 2)
    found = intervals(scores)
    for entry in found.values():
        low, high = entry["ci"]
        assert 0.0 <= low <= entry["iqm"] <= high <= 1.0
    np.random.seed(7)
    before = np.random.get_state()[1].copy()
    assert found == intervals(scores)
    assert np.array_equal(np.random.get_state()[1], before)  # the caller's generator untouched
    assert intervals({"dense-nav": scores["dense-nav"]})["dense-nav"] == found["dense-nav"]
    better = improvements(scores, "dense")
    assert set(better) == {"dense-nav"} and better["dense-nav"]["p"] > 0.8
    point, band = profiles(scores)
    assert point["dense-nav"][0] == 1.0 and point["dense"][0] == 4 / 6
    assert np.all(np.diff(point["dense"]) <= 0) and band["dense"].shape == (2, len(point["dense"]))


def test_the_markdown_names_each_variant_and_the_reference():
    text = aggregate_markdown(_table())
    assert "| dense | medium, hard | 3 |" in text and "| dense-nav | medium, hard | 3 |" in text
    assert "Probability of improvement over `dense`" in text


def test_the_profiles_title_names_grey_only_beside_other_variants(monkeypatch, tmp_path):
    import taskdecomp.experiments.figures as figures
    from taskdecomp.experiments.intervals import plot_profiles

    titles = []
    monkeypatch.setattr(figures, "save", lambda f, path: titles.append(f._suptitle.get_text()))
    scores = score_table(_table())
    plot_profiles(scores, tmp_path / "both.png")
    plot_profiles({"dense": scores["dense"]}, tmp_path / "one.png")
    assert "grey: the other variants" in titles[0]
    assert "grey" not in titles[1] and "band" in titles[1]
