"""Every case of the bad-input corpus: a bad input refused with its exit status and a message
naming the fault and the fix, in one line, within the time limit, no traceback, nothing
written, changed or removed; a rightly accepted input (exit 0 in its case) accepted."""

from __future__ import annotations

import pytest

import bad_input_cases as corpus

CASES = corpus.cases()


def test_the_corpus_is_large_and_holds_inputs_to_accept():
    assert len(CASES) >= 400
    assert sum(case.exit == 0 for case in CASES) >= 30


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_a_bad_input_is_refused_in_one_line_leaving_nothing(case, tmp_path, monkeypatch):
    corpus.make_fixtures(tmp_path)
    monkeypatch.chdir(tmp_path)
    outcome = corpus.run(case, tmp_path)
    verdict = outcome.verdict(case)
    if case.exit == 0:
        assert verdict == "accepted rightly", (verdict, outcome.stderr, outcome.stdout)
        return
    assert verdict == "refused cleanly", (
        verdict,
        outcome.stderr,
        outcome.files_left,
        outcome.files_lost,
    )
    assert case.says, "a case says what its refusal must say"
    # the refusal is the last line (a step that ran past a second said so before it)
    assert outcome.stderr.strip().splitlines()[-1].startswith("taskdecomp"), outcome.stderr
