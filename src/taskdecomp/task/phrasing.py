"""Words as people say them -> the forms the grammar reads, before constraints are split off.

Holds:
    rephrase -- a command's words (lowercased, near misses already applied) -> (the words in
        the grammar's forms, notes on what was rewritten); CommandError for a question about
        the world, a time, or an order put on a step.
    WORDS -- every word the rewrites read, so that none of them is taken for a near miss.

Each rewrite keeps the meaning or refuses; none drops a word that carries one:

- request frames: "would it be possible to", "do you think you could", "would you be able
  to", "mind" / "would you mind" + -ing, "I'd love it if" / "I'd appreciate it if (you)":
  this "if" is the request, not a condition; "can / could / should the apple go (end up) on
  the table?" is "the apple goes on the table";
- questions about the world ("is the apple in the fridge?", "where is the key?"): refused;
- times ("tomorrow", "in five minutes"): refused; "by the time I get back" is now, noted;
- self-corrections: "no wait", "sorry", "I mean", "actually", "or rather", "er" before a
  place or a thing replace the place or thing said just before; "uh", "um" alone are dropped;
- "on the table, not in the fridge": the place not meant, after the one meant, is dropped
  (noted); "not" before the place meant stays, and is refused as a negation;
- "both the apple and the key" is "the apple and the key"; "put away X in Y" is "put X in Y";
- places said first: "on the table, put the apple", "into the fridge goes the key", "the
  table is where the apple should go";
- "where the book is": after a place, a check that the book is there; with no place, the
  book's holder is the place;
- order: "followed by" is "then"; "A, but before that B", "A after (you put) B", "before
  (you put) A, B", "once you've put B, A", "start by" and "in that order" put the
  objectives in the order they are to be done, as "first ..., then ...".
"""

from __future__ import annotations

import re

from taskdecomp.task.frames import END_FRAMES as _END_FRAMES
from taskdecomp.task.frames import FRAMES as _FRAMES
from taskdecomp.task.frames import LEISURE, NEEDS
from taskdecomp.task.frames import MODAL_GO as _MODAL_GO
from taskdecomp.task.frames import goes as _goes
from taskdecomp.task.instead import instead, named_back, same_thing
from taskdecomp.task.rewrites import (
    NP_START,
    PAST,
    SEPARATORS,
    away,
    both,
    fronted,
    is_prep,
    is_verb,
    parentheses,
    particles,
    past_request,
    placed_back,
    split_is,
    text_of,
    thing_corrected,
    word_class,
)
from taskdecomp.task.words import CommandError, Vocabulary

__all__ = ["WORDS", "rephrase"]

_QUESTION = {"is", "are", "was", "were", "does", "did", "where", "what", "which", "who", "whose",
             "how", "why", "has", "have", "am"}  # fmt: skip
_DEADLINE = re.compile(
    r",? (?:by the time|before) (?:i|we) (?:get|come|am|are|'m) (?:back|home|in)"
    r"|,? by the time i'm (?:back|home)"
)
_TIMES = re.compile(
    r"\b(?:tomorrow|tonight|today|later|yesterday|noon|midday|midnight|mornings?|evenings?|"
    r"afternoons?|nights?|o'clock|pm|minutes?|hours?|seconds|days?|weeks?|months?|weekends?|"
    r"dinner|lunch|breakfast|a while|monday|tuesday|wednesday|thursday|friday|saturday|"
    r"sunday)\b"
)
#: words that correct what was just said, and hesitations
_CORRECTIONS = ("no wait", "wait no", "no no", "sorry i mean", "sorry i meant", "i mean",
                "i meant", "or rather", "rather", "actually", "sorry", "no", "wait", "oops",
                "correction")  # fmt: skip
_FILLERS = ("uh", "um", "er", "erm", "uhm", "hmm", "ah")
_SEPARATORS = SEPARATORS
#: words that carry no meaning wherever they are said ("should really be")
_ADVERBS = {"really", "just", "definitely", "possibly", "kindly", "quickly", "carefully",
            "gently", "simply", "terribly", "awfully", "ever", "please", "pls", "plz"}  # fmt: skip
#: the words of "the apple goes on the table": an objective said without a verb
_PLACED = {"goes", "go", "belongs", "ends", "end"}


class _Rephraser:
    def __init__(self, vocabulary: Vocabulary, command: str) -> None:
        self.vocabulary, self.command = vocabulary, command
        self.asked = command.rstrip().endswith("?")
        self.notes: list[str] = []

    def fail(self, problem: str) -> CommandError:
        return CommandError(f"{self.vocabulary.scene.label}: {self.command!r}: {problem}")

    # -- the whole command as text ----------------------------------------------------------

    def frames(self, text: str) -> str:
        leisure = LEISURE.search(text)
        if leisure and not _goes_on(text[leisure.end() :]):
            said = leisure.group(0).strip(", ")
            self.notes.append(f"'{said}' read as now: a task has no clock, the plan starts at once")
            text = re.sub(r"^(?:but|so|and) ", "", LEISURE.sub("", text).strip(" ,"))
        text = NEEDS.sub(r"\1\3 goes \4 \2", text)
        deadline = _DEADLINE.search(text)
        if deadline:
            said = deadline.group(0).strip(", ").replace(" i ", " I ").replace(" i'm", " I'm")
            self.notes.append(f"'{said}' read as now: a task has no clock, the plan starts at once")
            text = text[: deadline.start()] + text[deadline.end() :]
        names = self.vocabulary.name_words
        time = next((m for m in _TIMES.finditer(text) if m.group(0) not in names), None)
        if time:
            raise self.fail(
                f"'{time.group(0)}': times ('tomorrow', 'at noon', 'for an hour') are not read: "
                "conditions and timing are not tasks this version can plan; say where things "
                "end up, and give the command when it is wanted"
            )
        asked = False
        for pattern, left in _FRAMES:
            text, count = re.subn(rf"(?:^|(?<=, )|(?<=; )){pattern}", left, text)
            asked = asked or count > 0
        text = re.sub(r"(?<=\band )(?:(?:don't|do not) forget|remember) to ", "", text)
        for pattern in _END_FRAMES:
            text, count = re.subn(rf",? {pattern}(?= ,| ;|$)", "", text)
            if count and pattern == "in that order":
                text = "first " + text
        text, asked = past_request(text, asked)
        text, count = _MODAL_GO.subn(lambda m: f"{m.group(1)} {_goes(m.group(2))}", text)
        first = text.split(" ", 1)[0]
        question = first in _QUESTION or (first == "do" and self.asked)
        if not (asked or count) and question and first not in names:
            raise self.fail(
                "is a question about the world, not a request: the robot answers no questions; "
                "say what goes where ('put the apple on the table')"
            )
        text = re.sub(rf"\b(?:make sure|ensure|see to it)(?: that)? ({NP_START} [^,;]+?) "
                      r"(?:is|are) (?=on |in |inside |at |onto |into )", r"\1 should be ",
                      text)  # fmt: skip
        return re.sub(r"\s+", " ", text).strip()

    # -- word lists -------------------------------------------------------------------------

    def corrections(self, words: list[str]) -> list[str]:
        words = instead(words, lambda w, k: self._marker(w, k)[1], self.fail, self.notes)
        i = 0
        while i < len(words):
            size, correcting = self._marker(words, i)
            if not size:
                i += 1
                continue
            j = i + size
            while True:  # "um, no, on the table": the markers and commas together
                while j < len(words) and words[j] == ",":
                    j += 1
                more, also = self._marker(words, j)
                if not more:
                    break
                j, correcting = j + more, correcting or also
            before, after = list(words[:i]), words[j:]
            while before and before[-1] == ",":
                before.pop()
            head = after[0] if after else ""
            det = word_class(head) == "DET"
            if not correcting and not det:
                words = before + after  # "on the, uh, table"
                i = len(before)
                continue
            if not before:
                words = after if (is_verb(head) or det or correcting) else words
                i = 0 if words is after else i + 1
                continue
            if not after and correcting:
                raise self.fail(
                    f"cannot read '{text_of(words[i:j])}' at the end: say the correction after "
                    "what it corrects ('put the book on the shelf, I mean on the desk')"
                )
            start = self._replaced(before, head)
            if start is None:
                i += 1  # not a correction: the word stays (and is read, or refused)
                continue
            span = same_thing(before, after) if is_verb(head) else None
            if span is not None:  # the clause of the thing corrected, where it was said
                end = next((k for k, w in enumerate(after) if w in _SEPARATORS), len(after))
                self.notes.append(f"'{text_of(after[:end])}' replaces "
                                  f"'{text_of(before[span[0] : span[1]])}'")  # fmt: skip
                words = [*before[: span[0]], *after[:end], *before[span[1] :], *after[end:]]
                i = span[0] + end
                continue
            thing = thing_corrected(self.vocabulary, before, start, after) if det else None
            if thing is not None:  # "put the milk on the counter, I mean the socks"
                words, i = thing
                continue
            if len(after) > 2 and "," in after[1:4]:
                cut = after.index(",", 1)
                if cut + 1 < len(after) and is_prep(after[cut + 1]):
                    after = after[:cut] + after[cut + 1 :]  # "I mean the yellow mug, on the"
            if is_verb(head):  # "..., no, put them on the bed": them, the thing corrected
                after = named_back(before[start:], after)
            words = before[:start] + after
            i = start
        return words

    def _marker(self, words: list[str], i: int) -> tuple[int, bool]:
        for phrase in _CORRECTIONS:
            parts = phrase.split()
            if words[i : i + len(parts)] == parts:
                single = len(parts) == 1 and phrase in ("no", "wait", "rather", "actually")
                after_comma = i == 0 or words[i - 1] == ","
                then_comma = i + 1 < len(words) and words[i + 1] == ","
                if single and not (after_comma and (then_comma or phrase != "no")):
                    continue
                return len(parts), True
        if i < len(words) and words[i] in _FILLERS:
            return 1, False
        return 0, False

    @staticmethod
    def _replaced(before: list[str], head: str) -> int | None:
        """Where what follows a correction starts to replace what came before it: the last
        place (a preposition next), the last thing or place named (a determiner next), or the
        last clause (a verb next)."""
        if is_prep(head):
            which = is_prep
        elif word_class(head) == "DET":
            which = _is_det
        elif is_verb(head):
            seps = [k for k, w in enumerate(before) if w in _SEPARATORS]
            return seps[-1] + 1 if seps else 0
        else:
            return None
        for k in range(len(before) - 1, -1, -1):
            if before[k] in _SEPARATORS:
                return None
            if which(before[k]):
                return k
        return None

    def contrast(self, words: list[str]) -> list[str]:
        """'put the key on the table, not in the fridge': the place not meant is dropped."""
        for i in range(len(words) - 2):
            if words[i : i + 2] != [",", "not"] or not is_prep(words[i + 2]):
                continue
            end = next((k for k in range(i + 3, len(words)) if words[k] in _SEPARATORS),
                       len(words))  # fmt: skip
            said = [w for w in words[i + 3 : end] if word_class(w) != "DET"]
            places = [k for k in range(i) if is_prep(words[k])]
            if not places:
                continue
            meant = [w for w in words[places[-1] + 1 : i] if word_class(w) != "DET"]
            if not said or said == meant:
                continue  # "on the table, not on the table": refused as a negation
            self.notes.append(f"'not {text_of(words[i + 2 : end])}': the place meant is said "
                              "before it; nothing else is read from it")  # fmt: skip
            return self.contrast(words[:i] + words[end:])
        return words

    def where(self, words: list[str]) -> list[str]:
        """', where the book is': a check after a place; the book's holder where none is
        (each "where" in turn: "the milk where the book is, and the key where the remote is")."""
        while True:
            rewritten = self._where(words)
            if rewritten is None:
                return words
            words = rewritten

    def _where(self, words: list[str]) -> list[str] | None:
        for i, word in enumerate(words):
            if word != "where" or i + 2 >= len(words) or word_class(words[i + 1]) != "DET":
                continue
            end = next((k for k in range(i + 1, len(words)) if words[k] in ("is", "are")), None)
            if end is None:
                continue
            np = [w for w in words[i + 2 : end] if word_class(w) != "DET"]
            lead = words[:i]
            while lead and lead[-1] == ",":
                lead.pop()
            start = max([k + 1 for k in range(len(lead)) if lead[k] in _SEPARATORS] or [0])
            clause = lead[start:]
            places = [k for k, w in enumerate(clause) if is_prep(w)]
            tail = words[end + 1 :]
            if places:  # "put the key on the shelf, where the book is"
                place = clause[places[-1] :]
                return [*lead, ";", *words[i + 1 : end + 1], *place, *tail]
            holder = self._holder(np, " ".join(words[i : end + 1]))
            return [*lead, "to", "the", *holder.split(), *tail]
        return None

    def _holder(self, np: list[str], said: str) -> str:
        found = [e for e in self.vocabulary.entities if np and e.matches(np)]
        things = [e for e in found if e.role == "movable"]
        if len(things) != 1:
            raise self.fail(f"'{said}': name one thing the scene has, and say where it goes")
        (thing,) = things
        obj = self.vocabulary.scene.object(thing.name)
        if obj.holder is None:
            raise self.fail(f"'{said}': the {thing.name} is on the floor: a thing goes on a "
                            "support or in a container; name it")  # fmt: skip
        self.notes.append(f"'{said}' read as the {obj.holder}: the {thing.name} is there")
        return obj.holder

    def order(self, words: list[str]) -> list[str]:
        """The objectives in the order they are to be done, as "first A, then B"."""
        text = text_of(words)
        text = re.sub(r"\b(?:and )?(?:after|once|when) (?:you've|you have|you're|you are) "
                      r"(?:done|finished)(?: with)? (?:that|this|it)\b|\b(?:and )?after doing "
                      r"(?:that|this)\b", "then", text)  # fmt: skip
        if re.search(r"\bfollowed by(?: ,| ;)*$", text):
            raise self.fail("'followed by' ends the command: say what follows it")
        text = re.sub(r"\bfollowed by\b", "then", text)
        found = re.search(r"(.+?) (?:, but before that|, before that|, but first) (.+)", text)
        if found:
            later, first = found.group(1).split(), found.group(2).split()
            text = text_of(["first", *placed_back(first, later), ",", "then", *later])
        words = text.split()
        for i, word in enumerate(words):
            said_by_you = i + 1 < len(words) and words[i + 1] in ("you've", "you", "you're")
            if word not in ("before", "after", "once") or (
                word == "once" and i and not said_by_you
            ):
                continue
            if i + 1 < len(words) and words[i + 1] in ("that", "this", "which"):
                continue  # "after that": a separator
            sub_start = i + 1
            while sub_start < len(words) and words[sub_start] in (
                "you", "you've", "you'd", "having", "we've", "i've", "we", "have", "i"
            ):  # fmt: skip
                sub_start += 1
            if sub_start >= len(words):
                continue
            head = words[sub_start]
            if word_class(head) == "STEP":
                end = next((k for k in range(sub_start, len(words)) if words[k] == ","),
                           len(words))  # fmt: skip
                raise self.fail(
                    f"'{text_of(words[i:end])}' orders a step ('{text_of(words[sub_start:end])}'): "
                    "the order of steps is the plan's; order the objectives ('first put the "
                    "key in the fridge, then put the apple on the table')"
                )
            if not (word_class(head) in ("VERB", "DET") or head in self.vocabulary.name_words):
                continue
            if i == 0:
                if "," not in words[sub_start:]:
                    continue
                comma = words.index(",", sub_start)
                sub, main = words[sub_start:comma], words[comma + 1 :]
            else:
                main, sub = words[:i], words[sub_start:]
                while main and main[-1] == ",":
                    main.pop()
            if not any(word_class(w) == "VERB" or w in _PLACED for w in sub):
                continue  # "before the door is closed": a condition, refused as one
            first, second = (main, sub) if word == "before" else (sub, main)
            if not first or not second:
                continue
            return ["first", *first, ",", "then", *second]
        return words


def _is_det(word: str) -> bool:
    return word_class(word) == "DET"


def _goes_on(rest: str) -> bool:
    """Whether the words after "when you get a chance" go on with its condition ("... and the
    door is open", "..., if ...", not "... and put the key on the sofa")."""
    found = re.match(r"[ ,]*(?:(if|while|unless|once|and|or) (\S+))?", rest)
    word, after = found.groups() if found else (None, None)
    if word in ("and", "or"):
        return not (is_verb(after or "") or after in ("then", "also", "please"))
    return word is not None


def rephrase(vocabulary: Vocabulary, command: str, words: list[str]) -> tuple[list[str], list]:
    """(the words in the grammar's forms, notes); see the module's docstring."""
    rephraser = _Rephraser(vocabulary, command)
    if "u" not in vocabulary.name_words:  # "could u put ...": you
        words = ["you" if w == "u" else w for w in words]
    words = [w for w in parentheses(split_is(words, vocabulary.name_words)) if w not in _ADVERBS]
    text = rephraser.frames(text_of(words))
    words = rephraser.corrections(text.split())
    words = rephraser.contrast(words)
    words = away(particles(both(fronted(text_of(words))).split()))
    words = rephraser.where(words)
    words = rephraser.order(words)
    return [w for w in words if w], rephraser.notes


def _words_of(patterns) -> set[str]:
    return {w for p in patterns for w in re.findall(r"[a-z]+(?:'[a-z]+)?", p) if len(w) > 1}


#: the words the rewrites read (never taken for near misses of others)
WORDS = _words_of([p for p, _ in _FRAMES] + _END_FRAMES + list(_CORRECTIONS) + list(_FILLERS)
                  + [LEISURE.pattern, NEEDS.pattern, "instead"]
                  + [_DEADLINE.pattern, _TIMES.pattern] + list(_QUESTION) + list(PAST)
                  + ["where", "followed", "having", "you've", "finished", "doing"])  # fmt: skip
