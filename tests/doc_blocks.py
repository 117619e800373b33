"""The code blocks of the README and the docs' pages, read for tests/test_readme.py to run.

A block is run unless the line before its fence (blank lines aside) is
``<!-- docs-test: skip REASON -->``; a YAML block after ``<!-- docs-test: file NAME -->`` is
written to NAME in the page's folder before any block runs (a grid file the commands read). ``python`` blocks are executed, one namespace per page; in ``bash`` blocks
the ``taskdecomp`` lines are run (a ``$`` line is a transcript: the lines after it are its
output, checked); other commands (``make``, ``tensorboard``) are not the package's.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^(\s*)(```|~~~)\s*([\w+-]*)")
DIRECTIVE = re.compile(r"<!--\s*docs-test:\s*(skip|file)\s+(.*?)\s*-->")


@dataclass(frozen=True)
class Block:
    page: Path
    line: int  # of the opening fence
    lang: str
    text: str
    skip: str | None = None  # the reason given in the page
    file: str | None = None  # where a YAML block is written

    @property
    def where(self) -> str:
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def code_blocks(page: Path) -> list[Block]:
    """Every fenced block of ``page``, with its indentation removed."""
    lines = page.read_text().splitlines()
    blocks, number = [], 0
    while number < len(lines):
        found = FENCE.match(lines[number])
        if not found:
            number += 1
            continue
        indent, mark, lang = found.groups()
        end = number + 1
        while end < len(lines) and lines[end].strip() != mark:
            end += 1
        body = "\n".join(line[len(indent) :] for line in lines[number + 1 : end])
        before = next((line for line in reversed(lines[:number]) if line.strip()), "")
        directive = DIRECTIVE.search(before)
        kind, value = directive.groups() if directive else (None, None)
        blocks.append(Block(page, number + 1, lang, body + "\n",
                            value if kind == "skip" else None, value if kind == "file" else None))  # fmt: skip
        number = end + 1
    return blocks


@dataclass(frozen=True)
class Command:
    argv: list[str]  # after `taskdecomp`
    text: str  # as the page writes it
    expected: list[str]  # a transcript's output lines


def commands(block: Block) -> tuple[list[Command], list[str]]:
    """The taskdecomp commands of a shell block (or of a transcript in a block of no
    language), and the other lines (commands not the package's)."""
    lines = block.text.replace("\\\n", " ").splitlines()
    transcript = any(line.startswith("$ ") for line in lines)
    if block.lang not in ("bash", "sh") and not transcript:
        return [], []  # a diagram, a listing, a file
    found: list[Command] = []
    others: list[str] = []
    for line in lines:
        if transcript and not line.startswith("$ "):
            if found:
                found[-1].expected.append(line)
            continue
        text = line.removeprefix("$ ").strip()
        words = shlex.split(text, comments=True)
        if not words:
            continue
        if Path(words[0]).name == "taskdecomp":
            found.append(Command(words[1:], text, []))
        else:
            others.append(text)
    return found, others
