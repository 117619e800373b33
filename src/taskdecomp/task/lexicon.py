"""The command grammar's words: each phrase a person may say, and the word class it has.

Holds:
    PHRASES -- phrase (a tuple of words) -> (class, canonical form); the lexer matches the
        longest phrase at each position.
    REFUSED -- the classes the parser refuses before parsing, with the reason it gives.
    CLASS_NAMES -- how an error names a class the parser expected.

Classes read by the grammar (:mod:`taskdecomp.task.grammar`): VERB (move something), STEP (a
step of any plan: go, open, unlock), PART (a verb's particle: up, out, back), PREP_SRC (where
the thing comes from: from, out of, off), PREP_LOC (in, on, inside: where the thing is, or
where it goes, by the verb and what follows), PREP_DEST (where it goes: into, onto, to, at),
WITH ("unlock the door with the key": steps only), DET, PRON (it, them), ME, BE (the state
forms: "the apple goes on the table"), SEP (between objectives: and, then, after that,
commas). WRAP phrases carry no role and are dropped ("could you", "please", "for me",
"robot"); the scene's names and colours are ENT, added per scene.
"""

from __future__ import annotations

from taskdecomp.task.verbs import PLACE_VERBS, STEP_VERBS, TAKE_VERBS, gerund

__all__ = ["CLASS_NAMES", "COLOR_WORDS", "PHRASES", "REFUSED", "TAKE_VERBS", "orders"]


def _words(classname: str, text: str) -> dict[tuple[str, ...], tuple[str, str]]:
    """'a b|c' -> {(a, b): (classname, 'a b'), (c,): (classname, 'c')}."""
    return {tuple(p.split()): (classname, p) for p in text.split("|")}


def _verbs(classname: str, verbs) -> dict[tuple[str, ...], tuple[str, str]]:
    """The verbs and their -ing forms, each read as the verb ("putting" is "put"; "go get"
    has no -ing form read)."""
    forms = {tuple(v.split()): (classname, v) for v in verbs}
    forms.update(
        (tuple(gerund(v).split()), (classname, v)) for v in verbs if not v.startswith("go ")
    )
    return forms


PHRASES: dict[tuple[str, ...], tuple[str, str]] = {
    **_verbs("VERB", PLACE_VERBS),
    **_verbs("VERB", sorted(TAKE_VERBS)),
    **_verbs("STEP", STEP_VERBS),
    **_words("PART", "up|down|out|back|over|along|across"),
    **_words("PREP_SRC", "from|out of|off|off of|out from|from inside|from within|from inside of"
                         "|from on top of|from off|out from inside|away from"),  # fmt: skip
    **_words("PREP_LOC", "in|on|inside|inside of|within|on top of|atop|upon"),
    **_words("PREP_DEST", "into|onto|on to|in to|to|at|over to|back to|back into|back onto"
                          "|towards|toward|up to|down on|down in|back on|back in"),  # fmt: skip
    **_words("WITH", "with|using"),
    **_words("DET", "the|a|an|my|your|our|his|her|their|this|that"),
    **_words("PRON", "it|them|they|both of them|the both of them|them both|the two of them"
                     "|this one|that one"
                     "|those|these|those ones|these ones"),  # fmt: skip
    **_words("THERE", "there|over there|right there|in there|on there|back there"),
    **_words("VIA", "through|via|past|by way of"),
    **_words("FACT", "is|are|lies|sits|is lying|is sitting|are lying|is sat|is kept"
                     "|is now|are now|is still|are still"),  # fmt: skip
    **_words("STATE", "closed|shut|locked|unlocked"),
    **_words("ME", "me|us"),
    **_words("BE", "goes|were|would be|ought to go|ought to end up|to end up|should be|must be"
                   "|needs to be|has to be|ought to be|to be|should go|must go|needs to go"
                   "|has to go|belongs|belong|ends up|end up|ended up|should end up|be|stays|stay"
                   "|should stay|sit|to go|moved|placed|brought|carried|taken|returned"),
    **_words("SEP", ",|;|and|then|and then|, then|after that|and after that|afterwards|"
                    "and afterwards|next|and next|finally|and finally|lastly|also|and also|"
                    "as well as|plus|and then also|after which|once done|when done|"
                    "once that's done|when that's done|once you're done|when you're done|so|and so"
                    "|and then after that|after which"),
    **_words("WRAP", "please|pls|plz|kindly|robot|hey|hey robot|hi|hello|ok|okay|oh|now|right now|"
                     "for me|thanks|thank you|thank you very much|cheers|could you|can you|"
                     "would you|will you|could you please|can you please|would you please|"
                     "will you please|would you kindly|you could|you can|you should|you must|"
                     "i want you to|i'd like you to|i would like you to|i need you to|"
                     "i want|i'd like|i would like|i need|we need|let's|lets|go ahead and|"
                     "go and|and go|make sure|make sure that|ensure|ensure that|see to it that|"
                     "could you go and|just|quickly|carefully|gently|again|too|as well|"
                     "first|first of all|to start|at once|immediately|soon|asap|"
                     "if you can|if you could|if possible|when you can|when you have time|"
                     "if you don't mind|if you do not mind|would you mind|do me a favour and|"
                     "do me a favor and|be so kind as to|that is|which is|that's|which's|"
                     "that are|which are|here|over here|right|really|maybe|perhaps|you ought to|"
                     "ought to|you might want to|you may want to|could you maybe|"
                     "can i ask you to|i'm asking you to|i ask you to|try to|try and"),
}  # fmt: skip

#: the separators' words that put what follows after what came before ("then", "after which")
_ORDER_WORDS = {"then", "afterwards", "next", "finally", "lastly"}
_ORDER_PHRASES = ("after that", "after which", "once done", "when done", "once that's done",
                  "when that's done", "once you're done", "when you're done")  # fmt: skip


def orders(separator: str) -> bool:
    """Whether a separator ("and then", "after which", a comma) says an order."""
    return bool(_ORDER_WORDS & set(separator.split())) or any(
        p in separator for p in _ORDER_PHRASES
    )


#: classes refused before parsing: a phrase of one says what the parser cannot read yet
REFUSED: dict[str, str] = {
    "NEG": "this negation is not one the parser reads (it reads 'without opening the fridge', "
    "'don't enter the kitchen', 'keep the door open'; --spec takes any formula): negations "
    "and constraints ('don't', 'without', 'never') of other forms are not tasks this version "
    "can plan: a task says where things end up",
    "COND": "conditions and timing ('if', 'when', 'before', 'until') are not read ('first ..., "
    "then ...' is; --spec takes any formula): they are not tasks this version "
    "can plan: say where things end up, one objective after another",
    "QUANT": "quantities ('all', 'every', 'two', 'some') are not supported: name each object",
    "BADVERB": "is not a task this version can plan: a task puts a movable object on a support "
    "or in a container",
    "CHOICE": "cannot be read: alternatives ('or', 'either', 'somewhere') are not supported: say "
    "which one",
    "BADREL": "is not a place this version can plan for: a thing goes on a support or in a "
    "container",
}
PHRASES.update(
    {
        **_words("NEG", "don't|do not|dont|never|not|without|avoid|no|nor|neither|except|"
                        "isn't|aren't|wasn't|can't|cannot|couldn't|wouldn't|no longer|nowhere|"
                        "didn't|did not|haven't|hasn't|"
                        "but not|instead of|rather than|doesn't|does not|mustn't|must not|"
                        "shouldn't|should not|won't|will not|stop"),
        **_words("COND", "if|unless|when|whenever|once|until|till|while|before|after|as soon as"
                         "|in case|only if|provided|because|since|so that"),
        **_words("QUANT", "all|every|each|both|some|any|everything|several|many|few|none|two|"
                          "nothing|anything|something|a couple|couple|a pair|pair|a bunch|"
                          "three|four|five|six|seven|eight|nine|ten|half|most|all of|both the|"
                          "every single|the rest|one of|more|less|twice|thrice"),
        **_words("BADVERB", "see|swap|exchange|wash|clean|cook|eat|drink|close|shut|lock|cut|"
                            "slice|heat|cool|"
                            "warm|chill|boil|fry|bake|turn|switch|push|kick|break|fix|repair|"
                            "give|hand|show|look|watch|fill|empty|pour|wipe|dry|fold|sort|"
                            "stack|hide|smell|taste|touch|hold|use|make|buy|sell|wait|stay in"
                            "|follow|pass|serve|feed|water|charge|play|read|write|paint|"
                            "tidy|clear|arrange|organise|organize|hit"),
        **_words("CHOICE", "or|either|whichever|or else|otherwise|anywhere|somewhere|wherever"),
        **_words("BADREL", "under|underneath|beneath|below|behind|beside|besides|next to|near|"
                           "nearby|by|above|over the|between|among|around|left of|right of|"
                           "in front of|close to|against|outside|outside of|away|far from|"
                           "across from|opposite"),
    }
)  # fmt: skip

#: the colours people say (MiniGrid's, with "gray"); a colour is a word of an object's name
COLOR_WORDS = {"gray": "grey"}

CLASS_NAMES = {
    "VERB": "a verb (put, move, bring, take)",
    "STEP": "a verb",
    "PART": "'up' or 'out'",
    "PREP_SRC": "'from'",
    "PREP_LOC": "'on' or 'in'",
    "PREP_DEST": "'to', 'onto' or 'into'",
    "WITH": "'with'",
    "DET": "'the'",
    "PRON": "'it'",
    "THERE": "'there'",
    "VIA": "'through'",
    "FACT": "'is'",
    "STATE": "'closed'",
    "ME": "'me'",
    "BE": "'goes'",
    "SEP": "'and' or 'then'",
    "ENT": "a name from the scene",
    "$END": "the end of the command",
}
