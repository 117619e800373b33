"""A damaged cache entry of each kind is made again, never trusted: the parsed grammar, the
knowledge base, a compiled game's .json and .z8, lark's parsers of commands and specs (the
plan cache's: tests/test_plan_cache.py)."""

from __future__ import annotations

import pickle

import pytest

from taskdecomp.cachefile import read_entry, read_files, write_entry, write_files


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("TASKDECOMP_CACHE", str(tmp_path))
    return tmp_path


@pytest.mark.parametrize(
    "damage", ["garbage", "cut", "other-key", "header-only", "payload-changed", "parse-fails"]
)
def test_the_checked_loader_refuses_and_removes_a_damaged_entry(cache, damage):
    path = cache / "entry.bin"
    assert write_entry(path, "key1", b"payload")
    raw = path.read_bytes()
    path.write_bytes(
        {
            "garbage": b"\x00\xff" * 40,
            "cut": raw[: len(raw) // 2],
            "other-key": raw.replace(b"key1", b"key2"),
            "header-only": raw.split(b"\n")[0] + b"\n",
            "payload-changed": raw.replace(b"payload", b"paYload"),
            "parse-fails": raw,
        }[damage]
    )

    def parse(payload: bytes) -> bytes:
        if damage == "parse-fails":
            raise ValueError("not what we wrote")
        return payload

    assert read_entry(path, "key1", parse) is None and not path.exists()
    assert write_entry(path, "key1", b"payload")
    assert read_entry(path, "key1", bytes) == b"payload"


def test_files_are_trusted_only_while_their_manifest_matches(cache):
    a, b = cache / "g.json", cache / "g.z8"
    a.write_text("{}")
    b.write_bytes(b"\x08game")
    manifest = cache / "g.sha256"
    assert not read_files(manifest, "g", [a, b])  # no manifest yet
    write_files(manifest, "g", [a, b])
    assert read_files(manifest, "g", [a, b])
    b.write_bytes(b"garbage")
    assert not read_files(manifest, "g", [a, b]) and not manifest.exists()


def test_a_grammar_entry_with_wrong_values_is_parsed_again(cache):
    from textworld.generator.game import GameOptions
    from textworld.generator.text_grammar import Grammar

    from taskdecomp.abstraction.game import _grammar_cache, _grammar_files, build_game
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task

    scene = load_scene("easy")
    build_game(scene, (default_task(scene),))  # parses and keeps the grammar
    from taskdecomp.abstraction.knowledge import knowledge_base

    options = GameOptions()
    options.kb = knowledge_base()
    files = _grammar_files(options)
    path, key = _grammar_cache(files)
    assert path.is_file()
    write_entry(path, key, pickle.dumps({name: "not a grammar" for name in files}))
    for name in files:
        Grammar._cache.pop(name, None)
    build_game(scene, (default_task(scene),))  # a TypeError deep in TextWorld before
    assert all(type(Grammar._cache[name]).__name__ == "TextGrammar" for name in files)
    assert read_entry(path, key, pickle.loads) is not None  # kept again, whole


def test_a_knowledge_base_entry_with_wrong_values_is_built_again(cache):
    import textworld

    from taskdecomp.abstraction import knowledge

    knowledge.knowledge_base.cache_clear()
    knowledge.knowledge_base()
    key = f"kb2-{textworld.__version__}-{knowledge.logic_digest()}"
    path = cache / "logic" / f"{key}.pickle"
    write_entry(path, key, pickle.dumps({"rules": "none"}))
    knowledge.knowledge_base.cache_clear()
    try:
        assert set(knowledge.RULES) <= set(knowledge.knowledge_base().rules)
    finally:
        knowledge.knowledge_base.cache_clear()


@pytest.mark.slow
@pytest.mark.parametrize("damage", ["z8-garbage", "json-cut"])
def test_a_damaged_compiled_game_is_compiled_again_and_plays(cache, damage):
    from taskdecomp.abstraction.game import compile_game
    from taskdecomp.abstraction.play import play
    from taskdecomp.scene import load_scene
    from taskdecomp.task import default_task

    scene = load_scene("easy")
    tasks = [default_task(scene)]
    game = compile_game(scene, tasks)
    assert game.z8_path is not None and game.json_path is not None
    if damage == "z8-garbage":  # "Fatal error: Unknown Z-code version" before
        game.z8_path.write_bytes(b"garbage" * 100)
    else:
        text = game.json_path.read_bytes()
        game.json_path.write_bytes(text[: len(text) // 2])
    again = compile_game(scene, tasks)
    assert again.z8_path is not None and again.z8_path.read_bytes()[0] == 8  # Z-machine v8
    said: list[str] = []
    lines = iter(["look\x00", "\udcff look", "look", "quit"])
    assert play(scene, tasks, ask=lambda prompt: next(lines), say=said.append) == 0
    assert sum("holds control characters, a NUL or bytes" in line for line in said) == 2


def test_a_kept_knowledge_base_works_in_a_process_of_another_hash_seed(cache):
    """A base pickled as it is keeps its names' hashes of the process that wrote it: read in
    another, no Inform7 predicate was found and the compiled game lost its goal (`plan`,
    then `play`: Inform 7 refused the source)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    code = (
        "from taskdecomp.abstraction.knowledge import knowledge_base; "
        "from textworld.logic import Signature; "
        "kb = knowledge_base(); print(kb.inform7_predicates.get(Signature('at', ['o', 'r'])) "
        "is not None, kb.inform7_predicates.get(Signature('on', ['o', 's'])) is not None)"
    )
    src = str(Path(__file__).parents[2] / "src")
    for seed in ("1", "2"):  # the first writes the entry, the second reads it
        env = {**os.environ, "PYTHONPATH": src, "PYTHONHASHSEED": seed}
        done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                              text=True, timeout=300)  # fmt: skip
        assert done.stdout.split() == ["True", "True"], done.stderr
    assert list((cache / "logic").glob("kb2-*.pickle"))


@pytest.mark.parametrize("damage", [None, b"not a parser", b""])
def test_the_parsers_are_kept_in_the_cache_and_a_damaged_one_built_again(cache, damage):
    # building lark's LALR tables took a twentieth of a cold plan; lark keeps them
    from taskdecomp.ltl import formula
    from taskdecomp.task import grammar

    for module, name in ((formula, "ltl-grammar"), (grammar, "command-grammar")):
        module._parser.cache_clear()
        kept = cache / f"{name}.lark"
        if damage is not None:
            module._parser()
            module._parser.cache_clear()
            kept.write_bytes(damage)
        module._parser()
        module._parser.cache_clear()
        assert kept.stat().st_size > 1000, name
    assert str(formula.parse_formula("F(on(apple, table))")) == "F on(apple, table)"
