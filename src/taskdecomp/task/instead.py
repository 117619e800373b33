"""Corrections that restate a whole clause: "put the socks in the drawer, actually put the
socks on the bed (instead)" (see :mod:`taskdecomp.task.phrasing`, which applies them).

Holds:
    instead -- "..., put the socks on the bed instead": "instead" at the end of a clause is a
        correction of the earlier clause naming the same thing (as if "actually" came before
        it); after a correction word it only confirms it; with nothing before it, the command
        is read as said (noted); with clauses before it none of which names the thing, refused.
        Its "it" or "them" is the thing of the clause just before ("put the socks on the sofa,
        put them on the bed instead").
    named_back -- "put the socks in the drawer, no, put them on the bed": the correction's
        "it" or "them" is the thing of the clause it replaces.
    same_thing -- the span of the last clause before a correction that names the thing the
        correction names ("put the socks in the drawer and the milk on the table, actually put
        the socks on the bed": the socks' clause, not the milk's).
"""

from __future__ import annotations

from collections.abc import Callable

from taskdecomp.task.rewrites import SEPARATORS, is_prep, is_verb, text_of, word_class

__all__ = ["instead", "named_back", "same_thing"]

_PRONOUNS = {"it", "them", "they", "those", "these", "that", "this", "one"}


def _thing(words: list[str]) -> list[str]:
    """The words naming the thing of a clause that starts with a verb ("put the red socks on
    the bed": red socks), [] for a pronoun or none."""
    out: list[str] = []
    for word in words[1:]:
        if is_prep(word) or word in SEPARATORS or word_class(word) == "PART":
            break
        if word_class(word) != "DET":
            out.append(word)
    return [] if not out or out[0] in _PRONOUNS else out


def _clauses(words: list[str]) -> list[tuple[int, int]]:
    """(start, end) of each stretch of words between separators."""
    spans, start = [], 0
    for k, word in enumerate([*words, ","]):
        if word in SEPARATORS:
            if k > start:
                spans.append((start, k))
            start = k + 1
    return spans


def _names(words: list[str], thing: list[str]) -> bool:
    size = len(thing)
    return any(words[k : k + size] == thing for k in range(len(words) - size + 1))


def same_thing(before: list[str], after: list[str]) -> tuple[int, int] | None:
    """(start, end) in ``before`` of the last clause naming the thing ``after`` (a clause
    starting with a verb) names, when it is not the last clause; None otherwise."""
    thing = _thing(after)
    spans = _clauses(before)
    if not thing or len(spans) < 2:
        return None
    for start, end in reversed(spans):
        if _names(before[start:end], thing):
            return None if (start, end) == spans[-1] else (start, end)
    return None


def instead(
    words: list[str],
    marked: Callable[[list[str], int], bool],
    fail: Callable[[str], Exception],
    notes: list[str],
) -> list[str]:
    """The words with each "instead" ending a clause read (see the module's docstring);
    ``marked(words, k)``: whether a correction word starts at k."""
    while "instead" in words:
        k = words.index("instead")
        if words[k + 1 : k + 2] == ["of"] or (k + 1 < len(words) and words[k + 1] not in
                                             SEPARATORS):  # fmt: skip
            return words  # "instead of": refused as a negation; else read as it stands
        start = max([j + 1 for j in range(k) if words[j] in SEPARATORS] or [0])
        rest = [*words[:k], *words[k + 1 :]]
        if any(marked(words, j) for j in range(max(0, start - 4), k)):
            words = rest  # "..., actually put the socks on the bed instead"
            continue
        clause = words[start:k]
        if not start:
            notes.append(f"'{text_of(clause)} instead': nothing said before it to replace; "
                         "read as said")  # fmt: skip
            words = rest
            continue
        thing = _thing(clause) if clause and is_verb(clause[0]) else []
        spans = _clauses(words[:start])
        # "put the socks on the sofa, put them on the bed instead": "them", the clause before's
        back = clause[1:2] in (["it"], ["them"]) and is_verb(clause[0]) and bool(spans)
        if back and not (is_verb(words[spans[-1][0]]) and _thing(words[slice(*spans[-1])])):
            back = False
        if not back and (not thing or not _names(words[:start], thing)):
            raise fail(
                f"'{text_of([*clause, 'instead'])}': it is not clear what it replaces; say the "
                "correction right after what it corrects, with 'actually' or 'I mean' ('put "
                "the socks in the drawer, actually put them on the bed')"
            )
        comma = [] if words[start - 1] == "," else [","]
        words = [*words[:start], *comma, "actually", *clause, *words[k + 1 :]]
    return words


def named_back(replaced: list[str], after: list[str]) -> list[str]:
    """``after`` (a correction starting with a verb) with its "it" or "them" replaced by the
    words naming the thing of ``replaced``, the clause it corrects."""
    if len(after) < 2 or after[1] not in ("it", "them") or not replaced or not is_verb(replaced[0]):
        return after
    named = []
    for word in replaced[1:]:
        if is_prep(word) or word in SEPARATORS or word_class(word) == "PART":
            break
        named.append(word)
    if not _thing(replaced):
        return after
    return [after[0], *named, *after[2:]]
