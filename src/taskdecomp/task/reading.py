"""What a command means in a scene: clauses -> objectives with roles -> checked Tasks.

Holds:
    read_clauses -- [Clause] + Vocabulary -> the tasks, the roles of each (thing, source,
        destination, room) and the notes on how words were mapped.

Roles. In a clause, a place after "from", "out of" or "off" is where the thing is (its
source), checked against the scene and never made a goal. A place after "into", "onto", "to"
or "at" is where it goes. "In" and "on" name where it goes after a verb that moves things
("put", "bring"), and where it is after a verb that picks things up ("take the apple in the
fridge") or when another place follows ("put the apple in the fridge on the table": the last
support named is the destination). A room after the destination is that destination's room; a
room alone is the destination when it holds a single support or container.

Objectives across clauses: a clause with a thing and no destination ("take the apple out of
the fridge") is completed by a later clause about the same thing ("... and put it on the
table"); "and the pear" after "put the apple" joins the pear to the apple's destination; "and
the pear" after a complete clause takes that clause's destination. "It" and "them" are the
things of the last clause; "the other one" is the thing of the same name not yet named;
"there", and "it" as a place, is the last destination. A statement ("the key is in the
drawer") is checked against the scene and names the thing for "it", never an objective; a
thing sent to a room alone and then to a support there is one objective. Each objective has
the group of the clause that gives its place, one more after each order word ("A and B, then
C": A and B in 0, C in 1). A thing put back, in a later group, where it starts ("put the key
on the table, then put it back in the drawer") is put on the first place on the way and ends
where it was; any other two places for one thing are refused.

Names: among the entities of the role wanted (and, for a thing, at the place said), a name or
alias said word for word wins over longer names ending with it ("the table" beside a "hall
table"); several left, none named exactly, or several of that exact name, are refused, listed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from taskdecomp.task.grammar import Clause, Phrase
from taskdecomp.task.model import Task, make_task
from taskdecomp.task.naming import Namer
from taskdecomp.task.verbs import TAKE_VERBS
from taskdecomp.task.words import Entity, Vocabulary, choices, either, exact_first

__all__ = ["read_clauses"]

_ON_WORDS = {"on", "onto", "on to", "on top of", "upon", "atop", "back on", "back onto", "down on"}
_IN_WORDS = {"in", "into", "in to", "inside", "inside of", "within", "back in", "back into",
             "down in"}  # fmt: skip


@dataclass
class _Objective:
    things: list[Entity]
    verb: str | None = None
    sources: list[tuple[Phrase, Entity]] = field(default_factory=list)
    destination: tuple[Phrase, Entity] | None = None
    room: Entity | None = None
    #: the group of the order said ("A and B, then C": A and B in 0, C in 1)
    group: int = 0
    #: the group of each thing said in an earlier group ("put the apple, then the pear on
    #: the table": the apple's)
    early: dict[str, int] = field(default_factory=dict)


class _Reader(Namer):
    """Clauses -> objectives, with the checks of the scene."""

    #: how many of the tasks read, the first ones, are places on the way (see read_clauses)
    waypoints = 0

    # -- clauses ----------------------------------------------------------------------------

    def read(self, clauses: list[Clause]) -> list[_Objective]:
        done: list[_Objective] = []
        pending: list[_Objective] = []
        previous: _Objective | None = None
        group = 0
        last_objective = max((i for i, c in enumerate(clauses) if c.kind not in ("step", "fact")),
                             default=-1)  # fmt: skip
        for number, clause in enumerate(clauses):
            group += clause.later
            if clause.kind == "step" and number > last_objective >= 0:
                raise self.fail(
                    f"'{clause.said}' comes after the last objective: a task ends with the "
                    "robot where it put the last thing, and opened things as the plan left "
                    "them; say the steps before the objectives, or leave them to the plan"
                )
            if clause.kind == "step":
                self.step(clause)
                continue
            if clause.kind == "fact":
                self.fact(clause)
                continue
            if clause.np is not None:
                things = self.resolve(clause.np, ("movable",), many=True)
                if len(things) > 1 and clause.np.pronoun is None:
                    things = self.pick_by_place(clause, things)
            elif pending and clause.phrases:
                things = [e for o in pending for e in o.things]
            elif self.last and clause.phrases and clause.verb is None:
                things = list(self.last)  # "... and then in the fridge"
            else:
                said = f"'{clause.verb}'" if clause.verb else f"'{clause.said}'"
                raise self.fail(f"{said} names no thing to move: name it")
            objective = _Objective(things, verb=clause.verb, group=group)
            bare = clause.verb is None and not clause.be
            open_before = previous is not None and previous in pending
            if bare and not clause.phrases and previous is not None and open_before:
                # "take the apple and the pear": one group, still without a place
                for thing in things:
                    for phrase, source in previous.sources:
                        self.check_source(thing, phrase, source)
                previous.things.extend(things)
                self.last = previous.things
                continue
            if bare and previous is not None and open_before and not previous.sources:
                # "put the apple and the pear on the table": the group takes the places
                # (and the verb) of the whole
                pending.remove(previous)
                early = {e.name: previous.group for e in previous.things}
                objective = _Objective([*previous.things, *things], verb=previous.verb,
                                       group=group, early={**early, **previous.early})  # fmt: skip
            self.last = objective.things
            if bare and not clause.phrases and previous is not None:
                objective.destination, objective.room = previous.destination, previous.room
                names = " and ".join(e.name for e in things)
                self.notes.append(f"the {names}: where the {previous.things[0].name} goes")
            else:
                self.places(clause.phrases, objective)
            if clause.me and objective.destination is None and objective.room is None:
                raise self.fail(
                    "the robot cannot hand things to a person; say where the "
                    f"{things[0].name} goes (a support or container)"
                )
            if objective.destination is None and objective.room is None:
                pending.append(objective)
            else:
                self.complete(objective, pending, done)
                done.append(objective)
                if objective.destination is not None:
                    self.last_place = objective.destination[1]
            previous = objective
        if pending:
            names = " and ".join(f"the {e.name}" for o in pending for e in o.things)
            raise self.fail(
                f"does not say where {names} {'go' if ' and ' in names else 'goes'}; "
                f"name a support or container ({choices(self.scene)})"
            )
        if not done:
            raise self.fail(
                "names no objective: a task puts a movable object on a support or in a container"
            )
        return done

    def pick_by_place(self, clause: Clause, candidates: list[Entity]) -> list[Entity]:
        """'the ball in the box' when two balls fit 'the ball': the one where the clause says
        it is, a name said word for word winning among those there. Still several (or none):
        refused, naming them."""
        trial = _Objective(candidates, verb=clause.verb)
        self.places(clause.phrases, trial, check=False)
        fits = [c for c in candidates if all(self.is_at(c, s) for _, s in trial.sources)]
        said = clause.np.text if clause.np else ""
        where = " and ".join(f"{self.relation_to(e)} the {e.name}" for _, e in trial.sources)
        if not fits and trial.sources:
            now = "; ".join(f"the {c.name} is {self.where(c)}" for c in candidates)
            raise self.fail(f"no {said} is {where}: {now}")
        words = [w for w in clause.np.words if w not in ("other", "another")] if clause.np else []
        fits = exact_first(fits, words)
        if len(fits) != 1:
            same = all(e.named_exactly(words) for e in fits)
            raise self.fail(f"'the {said}' could be {either(fits if same else candidates)}; "
                            "say which")  # fmt: skip
        if not fits[0].named_exactly(words):
            self.notes.append(f"'the {said}' read as the {fits[0].name}: the one {where}")
        self.mentioned.append(fits[0])
        return fits

    def step(self, clause: Clause) -> None:
        any_role = ("movable", "holder", "room", "fixed")
        if clause.np is not None:
            named = self.resolve(clause.np, any_role)
            if all(e.role == "movable" for e in named):
                self.last = named  # "find the key and put it on the table"
            elif len(named) == 1 and named[0].role in ("holder", "room"):
                self.last_place = named[0]  # "open the fridge and take the apple out of it"
        for phrase in clause.phrases:
            if phrase.cls != "THERE":
                self.resolve(phrase.np, any_role)
        note = f"'{clause.said}' is a step the plan takes where needed, not an objective"
        if note not in self.notes:
            self.notes.append(note)

    def places(self, phrases: list[Phrase], objective: _Objective, check: bool = True) -> None:
        """Sort a clause's phrases into sources, the destination and its room (and with
        ``check``, check the sources)."""
        for phrase in phrases:
            if phrase.cls == "WITH":
                raise self.fail(f"'with the {phrase.np.text}': say where the thing goes, and "
                                "leave the tools to the plan")  # fmt: skip
        places = ("holder", "room", "floor")
        resolved = [
            (p, self.there() if p.cls == "THERE" else self.resolve(p.np, places)[0])
            for p in phrases
        ]
        dest = ("PREP_DEST", "THERE")
        takes = objective.verb in TAKE_VERBS and not any(p.cls in dest for p, _ in resolved)
        rest = []
        for phrase, entity in resolved:
            if phrase.cls == "PREP_SRC" or (takes and phrase.cls == "PREP_LOC"):
                objective.sources.append((phrase, entity))
            else:
                rest.append((phrase, entity))
        for _, entity in rest:
            if entity.role == "floor":
                raise self.fail(
                    "the floor is not a destination: a task puts a thing on a support or in a "
                    f"container ({choices(self.scene)})"
                )
        holders = [i for i, (_, e) in enumerate(rest) if e.role == "holder"]
        last_holder = holders[-1] if holders else None
        for i, (phrase, entity) in enumerate(rest):
            if entity.role == "holder" and i != last_holder:
                if phrase.cls in dest:
                    other = rest[last_holder][1].name  # type: ignore[index]
                    raise self.fail(f"two destinations, the {entity.name} and the {other}")
                objective.sources.append((phrase, entity))
            elif entity.role == "holder":
                objective.destination = (phrase, entity)
            elif last_holder is not None and i < last_holder and phrase.cls == "PREP_LOC":
                # "put the apple in the living room on the table": where the apple is, or
                # else where the table is
                holder = self.scene.object(rest[last_holder][1].name)
                here = all(self.is_at(t, entity) for t in objective.things)
                if not here and self.scene.room_of(holder.cell) == entity.name:
                    objective.room = entity
                else:
                    objective.sources.append((phrase, entity))
            elif objective.room is not None:
                raise self.fail(f"two rooms, the {objective.room.name} and the {entity.name}")
            else:
                objective.room = entity
        for thing in objective.things if check else ():
            for phrase, source in objective.sources:
                self.check_source(thing, phrase, source)

    def check_source(self, thing: Entity, phrase: Phrase, source: Entity) -> None:
        if self.is_at(thing, source):
            return
        fix = ""
        if phrase.cls == "PREP_LOC":
            fix = f"; to put it there, say 'put the {thing.name} {phrase.prep} the {source.name}'"
        raise self.fail(
            f"the {thing.name} is {self.where(thing)}, not {self.relation_to(source)} the "
            f"{source.name}{fix}"
        )

    def complete(
        self, objective: _Objective, pending: list[_Objective], done: list[_Objective]
    ) -> None:
        """Give the objective the sources said for its things in earlier clauses; an earlier
        objective of the same things to a room alone ("take the remote to the bedroom and put
        it on the bed") is the room of this one's destination."""
        for earlier in list(done):
            if (
                earlier.destination is None
                and objective.destination is not None
                and all(e in objective.things for e in earlier.things)
            ):
                done.remove(earlier)
                objective.sources.extend(earlier.sources)
                if objective.room is None:
                    objective.room = earlier.room
        for earlier in list(pending):
            shared = [e for e in earlier.things if e in objective.things]
            if shared:
                objective.sources.extend(earlier.sources)
                earlier.things[:] = [e for e in earlier.things if e not in shared]
                if not earlier.things:
                    pending.remove(earlier)

    # -- tasks ------------------------------------------------------------------------------

    def tasks(self, objectives: list[_Objective]) -> tuple[list[Task], list[dict], list[int]]:
        """Checked tasks, one per thing, with the group of the order said of each: repeats
        merged (with a note), two ends for one thing refused, before each is checked against
        the scene."""
        chosen: dict[str, tuple[Entity, _Objective, Entity, str | None]] = {}
        on_the_way: list[tuple[Entity, _Objective, Entity, str | None]] = []
        for objective in objectives:
            support, said = self.support_of(objective)
            for thing in objective.things:
                earlier = chosen[thing.name][2] if thing.name in chosen else None
                group = objective.early.get(thing.name, objective.group)
                back = self.scene.object(thing.name).holder == support.name
                if (
                    earlier is not None
                    and earlier != support
                    and back
                    and group > self.group_of(chosen[thing.name][1], thing)
                ):  # "put the key on the table, then back in the drawer": a place on the way
                    on_the_way.append(chosen.pop(thing.name))
                    self.notes.append(
                        f"the {thing.name} {self.relation_to(earlier)} the {earlier.name} on "
                        f"the way: it ends {self.relation_to(support)} the {support.name}"
                    )
                elif earlier is not None and earlier != support:
                    raise self.fail(
                        f"the {thing.name} cannot end both {self.relation_to(earlier)} the "
                        f"{earlier.name} and {self.relation_to(support)} the {support.name}"
                    )
                if thing.name in chosen:
                    self.notes.append(f"the {thing.name} to the {support.name} was said more "
                                      "than once: one objective")  # fmt: skip
                    continue
                chosen[thing.name] = (thing, objective, support, said)
        tasks: list[Task] = []
        roles: list[dict] = []
        groups: list[int] = []
        self.waypoints = len(on_the_way)  # the first ones: places on the way, not ends
        for thing, objective, support, said in [*on_the_way, *chosen.values()]:
            groups.append(self.group_of(objective, thing))
            room = objective.room.name if objective.room else None
            task = make_task(self.scene, thing.name, support.name,
                             room or self.scene.room_of(self.scene.object(support.name).cell)
                             or "", back=any(w[0] is thing for w in on_the_way))  # fmt: skip
            self.note_relation(said, task)
            tasks.append(task)
            sources = sorted({e.name for _, e in objective.sources})
            roles.append({"object": task.object, "source": sources or None,
                          "destination": task.support, "room": task.room})  # fmt: skip
        return tasks, roles, groups

    @staticmethod
    def group_of(objective: _Objective, thing: Entity) -> int:
        return objective.early.get(thing.name, objective.group)

    def support_of(self, objective: _Objective) -> tuple[Entity, str | None]:
        if objective.destination is not None:
            phrase, entity = objective.destination
            return entity, phrase.prep
        room = objective.room
        assert room is not None
        holders = [o for o in self.scene.holders if self.scene.room_of(o.cell) == room.name]
        thing = objective.things[0].name
        if not holders:
            raise self.fail(f"the {room.name} has no support or container for the {thing}")
        if len(holders) > 1:
            listed = " or ".join(f"the {o.name}" for o in holders)
            raise self.fail(f"where in the {room.name} does the {thing} go? Say {listed}")
        (only,) = holders
        self.notes.append(f"the {room.name} has one support or container: the {only.name}")
        return next(e for e in self.vocabulary.entities if e.name == only.name), None

    def note_relation(self, said: str | None, task: Task) -> None:
        if said in _ON_WORDS and task.relation == "in":
            self.notes.append(f"'{said} the {task.support}' read as 'in the {task.support}': "
                              f"the {task.support} is a container")  # fmt: skip
        elif said in _IN_WORDS and task.relation == "on":
            self.notes.append(f"'{said} the {task.support}' read as 'on the {task.support}': "
                              f"the {task.support} is a support")  # fmt: skip


def read_clauses(vocabulary: Vocabulary, command: str, clauses: list[Clause]):
    """(tasks, roles, notes, groups, waypoints) of parsed clauses: ``groups`` the group of
    each task in the order said, counting the clauses after an order word (see the module's
    docstring for the rules); the first ``waypoints`` tasks are places a thing is put on the
    way, in a group before the one that says where it ends ("put the key on the table, then
    put it back in the drawer")."""
    reader = _Reader(vocabulary, command)
    objectives = reader.read(clauses)
    tasks, roles, groups = reader.tasks(objectives)
    return tasks, roles, reader.notes, groups, reader.waypoints
