"""The frames people put around a request, kept as data (:mod:`taskdecomp.task.phrasing`
applies them).

Holds:
    FRAMES -- (pattern, what is left) of the frames said before the command ("would it be
        possible to", "do you think you could", "I'd love it if"): none is a condition.
    END_FRAMES -- patterns of those said after it ("... would be great", "... when you get a
        chance", "... in that order").
    MODAL_GO -- "could the apple go on the table?": a question that asks for it.
    LEISURE -- "when you get a chance", "no rush", "at some point": said before or after
        the command, it asks for no time (a task has no clock): read as now, with a note.
    NEEDS -- "the table needs the apple on it": the holder said first, "it" the holder.
    goes -- "go" -> "goes", "end up" -> "ends up".
"""

from __future__ import annotations

import re

from taskdecomp.task.rewrites import NP_START

__all__ = ["END_FRAMES", "FRAMES", "LEISURE", "MODAL_GO", "NEEDS", "goes"]

#: request frames -> what is left of them ("" drops the frame)
FRAMES: list[tuple[str, str]] = [
    (r"(?:would|could|will|can) it (?:at all )?be (?:at all )?(?:possible|ok|okay) (?:at all )?"
     r"(?:for you )?(?:for (.+?) )?to (?:be )?", r"\1 "),
    (r"is it (?:at all )?(?:possible|ok|okay) (?:at all )?(?:for you )?(?:for (.+?) )?to "
     r"(?:be )?", r"\1 "),
    (r"do you think (?:that )?you (?:could|can|would|might) ", ""),
    (r"(?:would|could|will) you be (?:able|so kind as|kind enough) to ", ""),
    (r"are you able to ", ""),
    (r"(?:would|do|will) you mind ", ""),
    (r"mind ", ""),
    (r"any chance (?:that )?you (?:could|can|would|might) ", ""),
    (r"(?:it would|it'd|that would|that'd) be (?:great|nice|lovely|helpful|wonderful|good|"
     r"ideal|perfect|amazing) if (?:you (?:could|would|can) )?", ""),
    (r"i(?:'d| would)(?: really| so| very much)? (?:love|like|appreciate|prefer)(?: it)? if "
     r"(?:you (?:could |would |can )?)?", ""),
    (r"i(?:'d| would)(?: really)? (?:love|like) for ", ""),
    (r"i(?:'d| would)(?: really)? be (?:grateful|glad|happy|thankful) if (?:you "
     r"(?:could |would |can )?)?", ""),
    (r"i (?:was|am|'m) wondering if you (?:could|would|can|might) ", ""),
    (r"i wonder if you (?:could|would|can|might) ", ""),
    (r"how about ", ""),
    (r"what about ", ""),
    (r"why don't you ", ""),
    (r"why not ", ""),
    (r"maybe you could ", ""),
    (r"(?:start|begin) (?:off )?(?:by|with) ", "first "),
    (r"(?:(?:can|could|would|will) you )?be a (?:dear|love|star|darling) and ", ""),
    (r"to (?:start|begin) with ", "first "),
    (r"(?:(?:don't|do not) forget|remember) to ", ""),  # a request, not a negation
]  # fmt: skip
#: frames said after the command
END_FRAMES = [
    r"(?:would|'d) be (?:great|nice|lovely|helpful|wonderful|appreciated|good|ideal|perfect)",
    r"if you (?:want|like|wish|please|don't mind|do not mind|would|could)",
    r"in that order",
]
LEISURE = re.compile(
    r"(?:^|,? )(?:(?:when|whenever|if) you (?:get|have|find|got) (?:a|the) (?:chance|moment|"
    r"minute|sec|second|mo)|(?:when|whenever) you(?:'re| are) (?:free|ready|able)|whenever "
    r"you (?:can|like|want)|at some point|in your own time|when(?:ever)? convenient|no rush|"
    r"no hurry|there's no rush|there is no rush|no pressure)(?: ,)?(?= |$)"
)
NEEDS = re.compile(
    rf"(^|, |; |and |then )({NP_START} [^,;]+?) (?:needs|should have|must have|has to have|"
    rf"ought to have|needs to have|wants|could use|could do with) ({NP_START} [^,;]+?) "
    r"(on|in|inside|on top of) (?:it|them)(?=$| ,| ;| and )"
)
#: "could the apple go on the table?": a question that asks for the thing to go there
MODAL_GO = re.compile(
    rf"^(?:can|could|should|would|will|may|might|shall) ({NP_START} .+?) (go|end up)"
    r"(?= )"
)


def goes(verb: str) -> str:
    return {"go": "goes", "end up": "ends up"}[verb]
