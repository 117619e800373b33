"""Reading what a user hands taskdecomp: YAML and JSON documents with limits, text fields
checked, long echoes cut.

Holds:
    InputError -- a document that cannot be used: its file, line, field, problem and fix.
    MAX_DEPTH -- how deep a YAML or JSON document may nest (no file of ours needs 8 levels).
    YamlLoader -- PyYAML's safe loader reading booleans as YAML 1.2 does (true/false only).
    load_yaml -- the one way a YAML file is read: size, anchors, depth, then keys and text
        checked; every fault one line naming the file, line and field. libyaml reads what
        it can; a text with a fault is read again by PyYAML's own parser for its words.
    read_text -- a regular file's text, read up to a limit (never forever from a device).
    read_json -- a JSON file, its depth checked before the (recursive) decoder runs.
    text_fault -- what is wrong with a text field (empty, control characters), or None.
    clip_echoes -- a message on one line, each very long word it echoes cut short.
"""

from __future__ import annotations

import json
import os
import re
import stat
import unicodedata
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml

from taskdecomp.errors import TaskdecompError

__all__ = [
    "MAX_DEPTH",
    "InputError",
    "YamlLoader",
    "clip_echoes",
    "json_depth_fault",
    "load_yaml",
    "read_json",
    "read_text",
    "text_fault",
]

#: how deeply a YAML or JSON document may nest its lists and mappings
MAX_DEPTH = 32
#: the most characters of a one-line text field (a name, a setting's text)
MAX_TEXT = 2000
#: a path echoed in a message is cut past this many characters
MAX_PATH = 400
#: a word (a run of characters without a space) longer than this is cut when a message echoes it
MAX_ECHO = 200


class InputError(TaskdecompError):
    """A document that cannot be used, with the place at fault and how to fix it.

    Attributes:
        file: the file (or "<text>").
        line: 1-based line in the file, when known.
        field: the field at fault, dotted ("objects.F.kind"), when there is one.
        problem: what is wrong.
        fix: what would fix it.
    """

    def __init__(
        self,
        problem: str,
        *,
        file: str = "<text>",
        line: int | None = None,
        field: str | None = None,
        fix: str | None = None,
    ) -> None:
        self.file, self.line, self.field, self.problem, self.fix = file, line, field, problem, fix
        place = file if line is None else f"{file}:{line}"
        text = f"{place}: {field}: {problem}" if field else f"{place}: {problem}"
        super().__init__(f"{text}. {fix}" if fix else text)


class YamlLoader(yaml.SafeLoader):
    """YAML 1.2 booleans: only true/false. PyYAML's YAML 1.1 reads the key 'on' (as in
    'on: table') and the words yes/no/off as booleans."""


YamlLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)

_C_LOADER = getattr(yaml, "CSafeLoader", None)


class _FastLoader(_C_LOADER or yaml.SafeLoader):  # type: ignore[misc]
    """YamlLoader's resolvers on libyaml's parser (about ten times as fast)."""


_FastLoader.yaml_implicit_resolvers = YamlLoader.yaml_implicit_resolvers

_STR = "tag:yaml.org,2002:str"
_NAMED_TAGS = {
    "tag:yaml.org,2002:int": "a number",
    "tag:yaml.org,2002:float": "a number",
    "tag:yaml.org,2002:null": "null (nothing)",
    "tag:yaml.org,2002:bool": "a true/false value",
    "tag:yaml.org,2002:timestamp": "a date",
}


def text_fault(text: str, multiline: bool = False, limit: int = MAX_TEXT) -> str | None:
    """What is wrong with a text field, or None: empty, longer than ``limit`` characters, a
    line break or a tab in a one-line field, a control or formatting character (a byte that
    is not UTF-8, a NUL, an escape, a right-to-left override). A multi-line field (a map, a
    description) may be empty, long, and hold line breaks and tabs."""
    if not multiline and not text.strip():
        return "is empty text" if not text else "is only spaces"
    if not multiline and len(text) > limit:
        return f"is {len(text):,} characters long, more than the {limit:,} it may have"
    for position, char in enumerate(text):
        if char in "\n\t" and multiline:
            continue
        after = f"(after {text[:position][:40]!r})"
        if char in "\n\t":
            return f"holds a {'line break' if char == chr(10) else 'tab'} {after}"
        if "\udc80" <= char <= "\udcff":  # how Python reads a byte of a command line
            return f"holds the byte 0x{ord(char) - 0xDC00:02x}, not UTF-8 text {after}"
        if unicodedata.category(char) in ("Cc", "Cs", "Cf") and char != "\u200d":
            name = "a NUL byte" if char == "\0" else f"the control character {char!r}"
            return f"holds {name} {after}"
    return None


def _depth_fault(events: Iterable[yaml.Event], limit: int) -> tuple[int, int] | None:
    """(line, limit) where a YAML event stream nests deeper than ``limit``; also refuses
    anchors and aliases (line, 0). Linear and not recursive."""
    depth = 0
    for event in events:
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
            return event.start_mark.line + 1, 0
        if isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            depth += 1
            if depth > limit:
                return event.start_mark.line + 1, limit
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            depth -= 1
    return None


def _one_line(error: yaml.YAMLError) -> tuple[str, int | None]:
    if isinstance(error, yaml.MarkedYAMLError):
        mark = error.problem_mark or error.context_mark
        problem = " ".join(str(error.problem or error).split())
        if "'\\t'" in problem:
            problem = "a tab where YAML wants spaces (YAML indents with spaces only)"
        return problem, (mark.line + 1 if mark else None)
    return " ".join(str(error).split()), None


def load_yaml(
    text: str,
    file: str,
    *,
    what: str = "YAML file",
    multiline: tuple[str, ...] = (),
    error: type[InputError] = InputError,
    field_error: type[InputError] | None = None,
) -> tuple[Any, yaml.Node | None]:
    """The data and the node tree of a YAML text, or ``error`` naming the line at fault: not
    YAML (one line, not PyYAML's five), anchors or aliases, nested deeper than MAX_DEPTH, a
    key YAML reads as a number, null, true/false or a date (named as such), a key that is not
    one line of text, or a text value with control characters. ``multiline`` names the
    top-level fields that may hold line breaks (a map, a description); ``field_error``, when
    given, is raised for a fault of a key or a value, ``error`` for the others. The text is
    read by libyaml where PyYAML has it and the text has no fault; otherwise (or where
    libyaml is missing) by the pure-Python parser."""
    text = text.removeprefix("\ufeff")  # a byte-order mark some editors write first
    fast = _read_fast(text)
    if fast is not None:
        if fast[0] is not None:
            _check_nodes(fast[0], (), file, field_error or error, multiline)
        return fast[1], fast[0]
    try:
        fault = _depth_fault(yaml.parse(text, Loader=YamlLoader), MAX_DEPTH)
        if fault is not None and fault[1] == 0:
            raise error(
                f"YAML anchors and aliases (&name, *name) are not allowed in a {what}",
                file=file,
                line=fault[0],
                fix="Write the value out where it is used",
            )
        if fault is not None:
            raise error(
                f"lists and mappings nested more than {MAX_DEPTH} levels deep; a {what} "
                f"needs a few",
                file=file,
                line=fault[0],
                fix="Remove the extra brackets or indentation",
            )
        loader = YamlLoader(text)
        try:
            root = loader.get_single_node()
            if root is not None:
                _check_nodes(root, (), file, field_error or error, multiline)
            data = None if root is None else loader.construct_document(root)
        finally:
            loader.dispose()
    except yaml.YAMLError as reason:
        problem, line = _one_line(reason)
        raise error(
            f"not valid YAML: {problem}",
            file=file,
            line=line,
            fix="Check the indentation and quoting on that line",
        ) from None
    return data, root


def _read_fast(text: str) -> tuple[yaml.Node | None, Any] | None:
    """(the root node, the data) of ``text`` read by libyaml, or None where PyYAML has no
    libyaml, or the text has an anchor, nests deeper than MAX_DEPTH or does not read: the
    pure-Python reader then says what is wrong, in its words and lines. The depth is checked
    on libyaml's events (linear) before it composes: its composer recurses in C, and a file
    nested some 100,000 levels deep would crash the process."""
    if _C_LOADER is None:
        return None
    try:
        if _depth_fault(yaml.parse(text, Loader=_FastLoader), MAX_DEPTH) is not None:
            return None
        loader = _FastLoader(text)
        try:
            root = loader.get_single_node()
            return root, None if root is None else loader.construct_document(root)
        finally:
            loader.dispose()
    except yaml.YAMLError:
        return None


def _check_nodes(node, path, file, error, multiline) -> None:
    """Every key one line of text, said once; every text value free of control characters."""
    stack = [(node, path)]
    while stack:
        node, path = stack.pop()
        field = ".".join(str(p) for p in path) or None
        if isinstance(node, yaml.MappingNode):
            seen: dict[str, int] = {}
            for key, value in node.value:
                line = key.start_mark.line + 1
                problem, fix = _key_fault(key)
                if problem is None and key.value in seen:
                    problem = f"'{key.value}' is used twice (first on line {seen[key.value]})"
                    fix, field = (
                        "Give each entry its own name",
                        ".".join(map(str, (*path, key.value))),
                    )
                if problem is not None:
                    raise error(problem, file=file, line=line, field=field, fix=fix)
                seen[key.value] = line
                stack.append((value, (*path, key.value)))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((item, (*path, i)) for i, item in enumerate(node.value))
        elif node.tag == _STR:
            several = bool(path) and path[0] in multiline
            fault = text_fault(node.value, multiline=several)
            if fault:
                fix = "Remove that character" if several else "Write it as one line of plain text"
                raise error(fault, file=file, line=node.start_mark.line + 1, field=field, fix=fix)


def _key_fault(key: yaml.Node) -> tuple[str | None, str | None]:
    if not isinstance(key, yaml.ScalarNode):
        return "a key that is a list or mapping; a key is a name", "Write a name"
    if key.tag != _STR:
        seen = _NAMED_TAGS.get(key.tag, key.tag)
        return f"YAML reads the key {key.value!r} as {seen}, not as a name", (
            f"Quote it: '{key.value}': ..."
        )
    fault = text_fault(key.value)
    return (f"a key {fault}", "Give it a name of one line") if fault else (None, None)


def json_depth_fault(text: str, limit: int = MAX_DEPTH) -> int | None:
    """The depth past ``limit`` that a JSON text's brackets reach (outside strings), or None.
    Linear and not recursive: json.loads recurses, and would fail on a deep file."""
    depth, in_string, escaped = 0, False, False
    for char in text:
        if in_string:
            if escaped:
                escaped = False
            elif char == "\\":
                escaped = True
            elif char == '"':
                in_string = False
        elif char == '"':
            in_string = True
        elif char in "[{":
            depth += 1
            if depth > limit:
                return depth
        elif char in "]}":
            depth -= 1
    return None


def read_text(path: Path, what: str, max_bytes: int) -> str:
    """The UTF-8 text of the regular file ``path``, read up to ``max_bytes`` (a device such
    as /dev/zero, or a file that grows, cannot make it read forever; a pipe, which would
    block, is refused); InputError naming the file otherwise."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            raise InputError(
                f"not a regular file (a folder, a device or a pipe); give a {what} file",
                file=str(path),
            )
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as reason:
        problem = f"not a readable {what} ({reason.strerror or reason})"
        raise InputError(problem, file=str(path)) from None
    if len(data) > max_bytes:
        raise InputError(f"more than the {max_bytes:,} bytes a {what} may have", file=str(path))
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as reason:
        problem = f"not a readable {what}: not UTF-8 text ({reason})"
        raise InputError(problem, file=str(path)) from None


def read_json(path: Path, what: str, max_bytes: int = 10_000_000) -> Any:
    """The JSON document in ``path``; InputError (file named) when it cannot be read, is
    larger than ``max_bytes``, nests deeper than MAX_DEPTH or is not JSON."""
    text = read_text(path, f"{what} JSON", max_bytes)
    if json_depth_fault(text) is not None:
        problem = f"not a readable {what} JSON (nested more than {MAX_DEPTH} levels deep)"
        raise InputError(problem, file=str(path))
    try:
        return json.loads(text)
    except (json.JSONDecodeError, RecursionError) as reason:
        raise InputError(f"not a readable {what} JSON ({reason})", file=str(path)) from None


#: a word past MAX_ECHO characters without a '/', or any past MAX_PATH (a path may be long)
_LONG_WORD = re.compile(rf"[^\s/]{{{MAX_ECHO + 1},}}|\S{{{MAX_PATH + 1},}}")


def _shown(char: str) -> str:
    if "\udc80" <= char <= "\udcff":  # a byte of a command line that is not UTF-8
        return f"\\x{ord(char) - 0xDC00:02x}"
    if unicodedata.category(char) in ("Cc", "Cf", "Cs") and char != "\u200d":
        return repr(char)[1:-1]
    return char


def clip_echoes(message: str) -> str:
    """``message`` on one line: its line breaks, control characters and undecodable bytes
    written as escapes (a message never drives the terminal), each word longer than
    MAX_ECHO characters cut to its start and its length, so that an error echoing a
    10,000-letter word stays one short line."""

    def cut(match: re.Match) -> str:
        word = match.group(0)
        return f"{word[:40]}…[{len(word):,} characters]"

    return _LONG_WORD.sub(cut, "".join(map(_shown, message.strip())))
