"""The limits and checks every user input goes through (taskdecomp.inputs, the spec's
limits, a resume whose scene file changed): each at its boundary, so that a limit neither
refuses what it should let through nor lets through what it should refuse."""

from __future__ import annotations

import json
import time

import pytest

from taskdecomp.cli import main
from taskdecomp.inputs import (
    MAX_DEPTH,
    MAX_ECHO,
    InputError,
    clip_echoes,
    json_depth_fault,
    load_yaml,
    text_fault,
)
from taskdecomp.ltl import SpecError, parse_formula
from taskdecomp.ltl.formula import MAX_SPEC_ATOMS, MAX_SPEC_DEPTH


def _nested(depth: int) -> str:
    return "x: " + "[" * (depth - 1) + "]" * (depth - 1) + "\n"


def test_yaml_nested_to_the_limit_loads_and_one_level_more_is_refused_with_its_line():
    data, _ = load_yaml(_nested(MAX_DEPTH), "f.yaml")
    assert isinstance(data["x"], list)
    with pytest.raises(InputError) as caught:
        load_yaml("a: 1\n" + _nested(MAX_DEPTH + 1), "f.yaml")
    assert caught.value.line == 2 and f"more than {MAX_DEPTH} levels" in str(caught.value)


def test_yaml_nested_thousands_deep_is_refused_at_once_not_by_recursion():
    started = time.perf_counter()
    with pytest.raises(InputError, match="nested more than"):
        load_yaml(_nested(50_000), "f.yaml")
    assert time.perf_counter() - started < 5


def test_libyaml_and_pythons_parser_read_alike_and_refuse_alike(monkeypatch):
    from taskdecomp import inputs
    from taskdecomp.scene.loader import MULTILINE, scene_text

    if inputs._C_LOADER is None:
        pytest.skip("this PyYAML has no libyaml")
    good = [scene_text(name) for name in ("easy", "medium", "hard")]
    bad = [
        "a: [1\n",
        "a: &x 1\nb: *x\n",
        "a: 1\n" + _nested(MAX_DEPTH + 1),
        _nested(200_000),  # libyaml's composer, recursing in C, crashes on this
        "a:\n  b: 1\n c: 2\n",
        "a: 1\na: 2\n",
    ]
    assert all(inputs._read_fast(text) is not None for text in good)
    assert all(inputs._read_fast(text) is None for text in bad[:4])

    def read(text: str) -> object:
        try:
            return load_yaml(text, "f.yaml", multiline=MULTILINE)[0]
        except InputError as error:
            return str(error)

    by_libyaml = [read(text) for text in good + bad]
    monkeypatch.setattr(inputs, "_C_LOADER", None)
    assert [read(text) for text in good + bad] == by_libyaml
    assert all(isinstance(said, str) for said in by_libyaml[len(good) :])


@pytest.mark.parametrize(
    ("key", "said"),
    [("1", "as a number"), ("2.5", "as a number"), ("~", "as null"), ("null", "as null"),
     ("true", "as a true/false value"), ("2024-01-01", "as a date")],
)  # fmt: skip
def test_a_key_yaml_reads_as_another_type_is_named_for_what_it_is(key, said):
    with pytest.raises(InputError) as caught:
        load_yaml(f"objects:\n  {key}: {{kind: support}}\n", "f.yaml")
    assert f"YAML reads the key '{key}' {said}" in str(caught.value)
    assert caught.value.field == "objects" and caught.value.line == 2


@pytest.mark.parametrize("key", ["'1'", "!!str 1", "on", "yes", "'~'"])
def test_a_key_that_is_text_is_accepted(key):
    data, _ = load_yaml(f"objects:\n  {key}: {{kind: support}}\n", "f.yaml")
    assert list(data["objects"]) == [key.strip("'").removeprefix("!!str ")]


def test_a_key_said_twice_is_refused_with_both_lines():
    with pytest.raises(InputError, match=r"'a' is used twice \(first on line 2\)"):
        load_yaml("top:\n  a: 1\n  a: 2\n", "f.yaml")


@pytest.mark.parametrize(
    ("text", "fault"),
    [("", "is empty text"), ("  ", "is only spaces"), ("ta\nble", "holds a line break"),
     ("ta\0ble", "holds a NUL byte"), ("ta\tble", "holds a tab"),
     ("ta\x1bble", "control character '\\x1b'"), ("ta\u202eble", "control character"),
     ("ta\udcffble", "holds the byte 0xff, not UTF-8 text"),
     ("t" * 2001, "is 2,001 characters long, more than the 2,000")],
)  # fmt: skip
def test_text_faults_of_a_one_line_field(text, fault):
    assert fault in text_fault(text)


@pytest.mark.parametrize("text", ["table", "crème brûlée", "mum's table", "🍎", "t" * 2000])
def test_text_a_user_may_write(text):
    assert text_fault(text) is None


def test_a_multi_line_field_may_be_empty_long_and_hold_line_breaks_and_tabs_only():
    assert text_fault("", multiline=True) is None
    assert text_fault("row 1\n\trow 2\n" * 500, multiline=True) is None
    assert "NUL" in text_fault("row\0", multiline=True)


def test_a_long_echoed_word_is_cut_and_the_message_kept_on_one_line():
    word = "a" * 10_000
    message = clip_echoes(f"unknown word '{word}' in 'put the {word} on the table'")
    assert len(message) < 200 and message.endswith("on the table'")
    assert message.count("…[10,00") == 2 and "…[10,000 characters]" in message
    short = "w" * MAX_ECHO
    assert clip_echoes(f"path /a/{short}") == f"path /a/{short}"


def test_a_message_never_carries_a_control_character_to_the_terminal():
    shown = clip_echoes("object 'app\x1b[31mle' or 'tab\nle' or '\udcff' or 'a\0b'\n")
    assert shown == "object 'app\\x1b[31mle' or 'tab\\nle' or '\\xff' or 'a\\x00b'"


def test_json_depth_counts_brackets_outside_strings_only():
    assert json_depth_fault('{"a": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["}') is None
    assert json_depth_fault('["\\"", ' + "[" * 40 + "]" * 40 + "]") == MAX_DEPTH + 1
    text = json.dumps({"a": [[[[1]]]]})
    assert json_depth_fault(text, limit=5) is None and json_depth_fault(text, limit=4) == 5


def _chain(n: int) -> str:
    return " & ".join(["F on(apple, table)"] * n)


def test_spec_limits_at_their_boundaries():
    parse_formula("F(" * (MAX_SPEC_DEPTH - 1) + "on(apple, table)" + ")" * (MAX_SPEC_DEPTH - 1))
    with pytest.raises(SpecError, match=f"nests {MAX_SPEC_DEPTH + 1} levels deep"):
        parse_formula("F(" * MAX_SPEC_DEPTH + "on(apple, table)" + ")" * MAX_SPEC_DEPTH)
    parse_formula(_chain(MAX_SPEC_ATOMS))  # a flat & chain is one level, not one a term
    with pytest.raises(SpecError, match=f"{MAX_SPEC_ATOMS + 1} propositions"):
        parse_formula(_chain(MAX_SPEC_ATOMS + 1))
    with pytest.raises(SpecError, match="more than the 2,000"):
        parse_formula("open(door) U (" * 300 + "on(apple, table)" + ")" * 300)


def test_resume_after_the_scene_file_changed_says_so(tmp_path, capsys):
    from taskdecomp.cli import build_parser
    from taskdecomp.cli.common import config_from
    from taskdecomp.files import write_json
    from taskdecomp.scene.loader import scene_text

    scene, runs = tmp_path / "mine.yaml", tmp_path / "runs"
    scene.write_text(scene_text("medium"))
    args = ["train", "--scene", str(scene), "--frames", "2048", "--resume", "--runs-dir", str(runs)]
    config = config_from(build_parser().parse_args(args))
    started = runs / config.run_name  # named by the scene's hash: read before the edit
    write_json(started / "config.json", config.to_dict())
    scene.write_text(scene_text("medium").replace("apple is in", "apple sits in"))
    assert main(args) == 2

    error = capsys.readouterr().err
    assert f"the scene file {scene} changed since this run started" in error
    assert f"{started}: the scene file" in error
