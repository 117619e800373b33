"""Small rewrites of a command's words, each of one form people use (see
:mod:`taskdecomp.task.phrasing`, which applies them in turn).

Holds:
    word_class, is_prep, is_verb -- a single word's class in the lexicon.
    split_is -- "the apple's in the fridge" -> "the apple is in the fridge".
    parentheses -- "the book (the blue one)" -> "the blue book".
    fronted -- places said first: "on the table, put the apple", "into the fridge goes the
        key", "the table is where the apple should go".
    both -- "both the apple and the key" -> "the apple and the key"; "put both on the bed"
        -> "put both of them on the bed".
    away -- "put away the key in the fridge" -> "put the key in the fridge".
    particles -- "bring over the apple" (a particle, not "over the"), "put that on the table".
    placed_back -- "it" as a place and "there" in words said after what they refer to.
    past_request -- "(it would be nice) if you took the apple and put it on the table": a
        request in the past, with no main clause after it (else a condition, refused).
    thing_corrected -- "put the milk on the counter, I mean the socks": the thing corrected.
"""

from __future__ import annotations

import re

from taskdecomp.task.lexicon import PHRASES

__all__ = ["NP_START", "PAST", "SEPARATORS", "away", "both", "fronted", "is_prep", "is_verb",
           "parentheses", "particles", "past_request", "placed_back", "split_is", "text_of",
           "thing_corrected", "word_class"]  # fmt: skip

NP_START = r"(?:the|a|an|my|your|our|this|that)"
SEPARATORS = {",", ";", "and", "then"}
_NP_START = NP_START
_SEPARATORS = SEPARATORS


def word_class(word: str) -> str | None:
    found = PHRASES.get((word,))
    return found[0] if found else None


def is_prep(word: str) -> bool:
    return (word_class(word) or "").startswith("PREP_")


def is_verb(word: str) -> bool:
    return word_class(word) in ("VERB", "STEP")


def text_of(words: list[str]) -> str:
    return " ".join(words)


def split_is(words: list[str], names: set[str]) -> list[str]:
    """ "the apple's in the fridge", "what's on the shelf": the 's is 'is'."""
    out: list[str] = []
    for word in words:
        base = word[:-2] if word.endswith("'s") else None
        if base and (base in names or base in ("what", "where", "it", "who", "there")):
            out += [base, "is"]
        else:
            out.append(word)
    return out


def parentheses(words: list[str]) -> list[str]:
    """ "the book (the blue one)" -> "the blue book"; other brackets are commas."""
    while "(" in words:
        i = words.index("(")
        j = words.index(")", i) if ")" in words[i:] else len(words)
        inner = words[i + 1 : j]
        if len(inner) >= 3 and word_class(inner[0]) == "DET" and inner[-1] == "one" and i > 0:
            words = [*words[: i - 1], *inner[1:-1], words[i - 1], *words[j + 1 :]]
        else:
            words = [*words[:i], ",", *inner, ",", *words[j + 1 :]]
    return [w for w in words if w != ")"]


def fronted(text: str) -> str:
    """Places said first, put after the thing."""
    preps = r"(?:on|in|into|onto|inside|on top of|to)"
    text = re.sub(rf"(^|, |; |and ){preps.replace('(?:', '(')} ({_NP_START} [^,;]+?) "
                  rf"(?:goes|go|belongs|should go) ({_NP_START} [^,;]+?)(?=$| ,| ;| and )",
                  r"\1\4 goes \2 \3", text)  # fmt: skip
    text = re.sub(rf"(^|, |; )({_NP_START} [^,;]+?) (?:is|are) where ({_NP_START} [^,;]+?) "
                  r"(?:(?:should|must|needs to|need to|has to|have to|ought to) (?:go|be|belong|"
                  r"end up|stay)|goes|go|belongs|belong|ends up|end up|lives|live)"
                  r"(?=$| ,| ;| and )", r"\1\3 goes to \2", text)  # fmt: skip
    found = re.match(rf"^({preps} {_NP_START} [^,;]+?) , ((?:[^,;]+))(.*)$", text)
    if found and is_verb(found.group(2).split()[0]):
        text = f"{found.group(2)} {found.group(1)}{found.group(3)}"
    return text


def both(text: str) -> str:
    """'both the apple and the key'; and 'the red ball, the one on the table, ...': the
    place of a thing said between commas is where it is, as 'the red ball on the table'."""
    text = re.sub(r" , (?:the one|the one that is|the one that's|which is|that is) "
                  r"((?:on|in|inside|from|off) [^,;]+?) , ", r" \1 ", text)  # fmt: skip
    text = re.sub(rf"\bboth (?={_NP_START} [^,;]+? and )", "", text)
    # 'put both on the bed': 'both' before a place is 'both of them'
    return re.sub(
        r"(?<!them )\bboth (?=(?:on|onto|in|into|inside|to|back|away)\b)", "both of them ", text
    )


def away(words: list[str]) -> list[str]:
    """'put away the key in the fridge', 'put the sweater away in the wardrobe': "away" with
    a place after it in the clause is no place ("put the apple away" alone is refused)."""
    out = list(words)
    for i in range(len(out) - 1, 0, -1):
        if out[i] != "away" or out[i + 1 : i + 2] == ["from"]:
            continue  # "keep away from the kitchen": a constraint
        end = next((k for k in range(i, len(out)) if out[k] in _SEPARATORS), len(out))
        verb = next((k for k in range(i - 1, -1, -1) if is_verb(out[k]) or out[k] in
                     _SEPARATORS), None)  # fmt: skip
        placed = any(w in ("in", "into", "on", "onto", "inside", "to") for w in out[i + 1 : end])
        if placed and verb is not None and is_verb(out[verb]):
            del out[i]
    return out


def particles(words: list[str]) -> list[str]:
    """'bring over the apple': "over" after a verb is its particle, not "over the" (above);
    'put that on the table': "that" with no name after it is "that one"."""
    out: list[str] = []
    for i, word in enumerate(words):
        nxt = words[i + 1] if i + 1 < len(words) else ""
        if word == "over" and out and is_verb(out[-1]) and word_class(nxt) == "DET":
            continue
        after = bool(out) and out[-1] in ("after", "before", "like", "do", "done")
        if word == "that" and not after and (not nxt or nxt in _SEPARATORS or is_prep(nxt)):
            out += ["that", "one"]
            continue
        out.append(word)
    return out


def placed_back(words: list[str], before: list[str]) -> list[str]:
    """'put the apple on the table, but first put the key on it': said first but done first,
    "it" as a place and "there" are the place of the words said before them."""
    preps = [k for k, w in enumerate(before) if is_prep(w)]
    if not preps:
        return words
    place = before[preps[-1] :]
    out: list[str] = []
    for k, word in enumerate(words):
        if word == "it" and out and is_prep(out[-1]):
            out[-1:] = place
        elif word == "there" and (k == len(words) - 1 or words[k + 1] in SEPARATORS | {"too"}):
            out += place
        else:
            out.append(word)
    return out


def thing_corrected(
    vocabulary, before: list[str], start: int, after: list[str]
) -> tuple[list[str], int] | None:
    """A correction naming a movable thing after a place ("the socks" after "on the
    counter", ``before[start]`` the place's determiner, ``after`` the correction's words):
    (the words with the clause's thing replaced, where the thing starts), or None where the
    words are not that (a place corrects the place)."""
    end = 1
    while end < len(after) and after[end] in vocabulary.name_words:
        end += 1
    named = [e for e in vocabulary.entities if end > 1 and e.matches(after[1:end])]
    if not named or any(e.role != "movable" for e in named) or not start:
        return None
    if not is_prep(before[start - 1]):
        return None
    for k in range(start - 2, -1, -1):
        if before[k] in SEPARATORS or is_verb(before[k]):
            return None
        if word_class(before[k]) == "DET" and k and is_verb(before[k - 1]):
            return [*before[:k], *after[:end], *before[start - 1 :], *after[end:]], k
    return None


#: the past forms of a request ("if you took ..."), with their verbs
PAST = {"took": "take", "brought": "bring", "placed": "place", "moved": "move", "got": "get",
        "carried": "carry", "grabbed": "grab", "picked": "pick", "fetched": "fetch",
        "dropped": "drop", "removed": "remove", "stored": "store"}  # fmt: skip
_PAST_FORMS = "|".join(PAST)
_IF_PAST = re.compile(rf"^(if )?(?:you )?(?:{_PAST_FORMS}|put|set)\b(?!.* , )")


def past_request(text: str, asked: bool) -> tuple[str, bool]:
    """(the text with a request in the past as the verbs, whether it is a request): "if you
    took the apple and put it on the table" (or after a request frame, "I'd appreciate it if
    you brought ..."); one with a main clause after it is left, a condition."""
    past = _IF_PAST.search(text)
    if not past or not (past.group(1) or asked):
        return text, asked
    text = re.sub(rf"(?:^(?:if )?(?:you )?|(?<=\band ))({_PAST_FORMS})\b",
                  lambda m: PAST[m.group(1)], text)  # fmt: skip
    return re.sub(r"^(?:if )?you ", "", text), True
