"""Every case of the bad-input corpus: the exit status, the message naming the fault and the
fix, within the time limit, no traceback, and nothing written."""

from __future__ import annotations

import pytest

import bad_input_cases as corpus

CASES = corpus.cases()


def test_the_corpus_is_large():
    assert len(CASES) >= 120


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_a_bad_input_is_refused_in_one_line_leaving_nothing(case, tmp_path, monkeypatch):
    corpus.make_fixtures(tmp_path)
    monkeypatch.chdir(tmp_path)
    outcome = corpus.run(case, tmp_path)
    assert outcome.kind == "refused", (outcome.kind, outcome.stderr)
    assert outcome.status == case.exit, outcome.stderr
    says = case.says.replace("{tmp}", str(tmp_path))
    assert says and says in outcome.stderr, outcome.stderr
    assert outcome.files_left == ()
    assert outcome.files_lost == ()
    ours = [line for line in outcome.stderr.splitlines() if line.startswith("taskdecomp: error:")]
    assert len(ours) == 1 or "usage:" in outcome.stderr  # argparse prints its usage first
