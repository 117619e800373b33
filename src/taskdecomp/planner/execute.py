"""A plan carried out in the simulator before anyone is shown it.

Holds:
    carry_out -- the plan's commands realized in MiniGrid from every start direction, the
        facts of both worlds compared after each; a thing on the floor that stands in the
        only way is moved aside (its take and drop put in the plan), carried back to the zone
        the robot came from when it lies in a corridor one cell wide (no cell aside there),
        or taken from the doorway when it lies just past a door; else the plan is refused
        with the command, the start direction and what stands in the way, named.
    CarryOutError -- no plan the robot can carry out was found from the abstract one.

Why. The text game does not see where things lie inside a room: a ball on the floor in the
only gap between two pieces of furniture blocks the way in MiniGrid, never in TextWorld. A
plan printed must be one the robot can carry out; this is verify's faithfulness check, run on
every plan, with the one repair the abstraction allows (the thing in the way taken and set
down where it leaves its zone walkable: :func:`taskdecomp.abstraction.realize.drop_cell`).
"""

from __future__ import annotations

import copy

from taskdecomp.abstraction.facts import facts_of_state
from taskdecomp.abstraction.realize import RealizationError, realize, realize_all
from taskdecomp.errors import TaskdecompError
from taskdecomp.scene.geometry import OPPOSITE
from taskdecomp.scene.model import DIRECTIONS, Scene
from taskdecomp.scene.zones import zones_without_drop
from taskdecomp.simulator.env import SceneEnv
from taskdecomp.simulator.state import SimState
from taskdecomp.task.model import Task

__all__ = ["CarryOutError", "carry_out"]

#: repaired plans checked before the plan is refused
MAX_TRIES = 24


class CarryOutError(TaskdecompError):
    """The plan has a command the robot cannot carry out in the simulator."""


class _StepFailedError(Exception):
    def __init__(self, direction: int, index: int, reason: str, seen: list | None) -> None:
        #: per command up to the failed one: (hand free, the agent's zone, things on the
        #: floor by cell); None when the facts disagree (nothing to repair)
        self.direction, self.index, self.reason, self.seen = direction, index, reason, seen


def carry_out(
    scene: Scene, tasks, spec, commands: tuple[str, ...], grounded
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The commands, checked (and repaired) in the simulator; and a note per repair.

    ``grounded``: the game's :class:`~taskdecomp.planner.grounded.GroundedGame`, whose
    actions (pruned ones too) step the abstract state.

    Raises:
        CarryOutError: a command fails from some start direction and no repair helps.
    """
    frontier: list[tuple[tuple[str, ...], tuple[str, ...]]] = [(commands, ())]
    tried = {commands}
    first = None
    broken: CarryOutError | None = None
    for _ in range(MAX_TRIES):
        if not frontier:
            break
        plan, notes = frontier.pop(0)
        try:
            _check(scene, tasks, spec, plan, grounded)
            if notes and spec is not None:
                _keeps_spec(scene, spec, plan, grounded, notes)
            return plan, notes
        except CarryOutError as error:  # carried out, but the repair breaks the spec
            broken = broken or error
        except _StepFailedError as failure:
            first = first or (plan, failure)
            for fixed, note in _repairs(scene, tasks, spec, plan, failure):
                if fixed not in tried:
                    tried.add(fixed)
                    frontier.append((fixed, (*notes, note)))
    if broken is not None:
        raise broken
    assert first is not None  # the loop ran at least once
    plan, why = first
    raise CarryOutError(
        f"{scene.label}: the plan cannot be carried out in the simulator: facing "
        f"{DIRECTIONS[why.direction]} at the start, command {why.index + 1} "
        f"'{plan[why.index]}': {why.reason}"
        + ("" if not frontier else f" (and no repair of {MAX_TRIES} tried carried it out)")
        + (_FLOOR if "no free cell" in why.reason else _MOVE)
    )


def _keeps_spec(scene: Scene, spec, commands, grounded, notes) -> None:
    """Raises CarryOutError when the repaired ``commands`` break ``spec`` (a constraint the
    planned commands kept, such as 'leave the ball where it is', that the moves a repair put
    in break), or no longer end where it is kept."""
    from taskdecomp.planner.product import fact_letters

    automaton = spec.automaton
    masks = fact_letters(grounded, automaton.atoms)

    def letter(state: int) -> int:
        return sum(1 << i for i, mask in enumerate(masks) if state & mask)

    state = grounded.start
    q = automaton.start(letter(state))
    index = len(commands) - 1  # the command that breaks it: the last, if it ends unkept
    for at, command in enumerate(commands):
        after = _step(grounded, state, command)
        if after is None:  # not a command of the text game here: the check above says so
            return
        state = after
        q = automaton.step(q, letter(state))
        if q == automaton.dead:
            index = at
            break
    else:
        if q in automaton.accepting:
            return
    raise CarryOutError(
        f"{scene.label}: the plan cannot be carried out in the simulator without breaking "
        f"'{spec.text}': {'; '.join(notes)}, and command {index + 1} '{commands[index]}' "
        f"breaks it. Move what stands in the way on the map, or leave out the constraint "
        f"(taskdecomp verify shows every check)"
    )


_MOVE = ". Move what stands in the way on the map (taskdecomp verify shows every check)"
#: the text game lets a room take any number of things on its floor, the robot only as many
#: as it has cells that leave every way, door and piece of furniture reachable
_FLOOR = (
    ". The room has too little free floor for all the plan sets down there out of everyone's "
    "way: give it more floor cells on the map, or a holder to put things on "
    "(taskdecomp verify shows every check)"
)


def _env(scene: Scene, tasks, spec) -> SceneEnv:
    task = tasks[0] if tasks else None
    if task is None and spec is None:
        task = Task(*_any_placement(scene))
    return SceneEnv(scene, task, spec=spec if task is None else None)


def _any_placement(scene: Scene) -> tuple[str, str, str]:
    thing = next(o for o in scene.objects if o.is_movable)
    holder = next(o for o in scene.holders if o.name != thing.holder)
    return thing.name, holder.name, scene.room_of(holder.cell) or ""


def _fact_names(grounded) -> list[tuple[str, ...]]:
    """The named tuple of each fact of the grounded game, by its bit."""
    name = grounded.text_game.name_of
    return [(f.name, *(name(v.name) for v in f.arguments)) for f in grounded.facts]


def _named(names: list[tuple[str, ...]], state: int) -> frozenset[tuple[str, ...]]:
    """The facts of ``state`` named, visiting its set bits only."""
    facts = []
    while state:
        low = state & -state
        facts.append(names[low.bit_length() - 1])
        state ^= low
    return frozenset(facts)


def _step(grounded, state: int, command: str) -> int | None:
    for action in grounded.actions:
        if action.command == command and state & action.pre == action.pre:
            return grounded.apply(state, action)
    return None


def _check(scene: Scene, tasks, spec, commands, grounded) -> None:
    directions = range(4) if scene.agent_direction is None else [scene.agent_direction]
    names = _fact_names(grounded)
    for direction in directions:
        env = _start(scene, tasks, spec, direction)
        state = grounded.start
        seen: list = []
        steps = realize_all(env, commands)
        now = env.dfa_state()  # the simulator's state before each command, read once
        for index, command in enumerate(commands):
            seen.append(_summary(scene, now))
            try:
                comparable = next(steps)
            except (RealizationError, KeyError) as error:
                raise _StepFailedError(direction, index, str(error), seen) from None
            after = _step(grounded, state, command)
            if after is None:
                reason = "not a command of the text game here"
                raise _StepFailedError(direction, index, reason, None)
            state = after
            now = env.dfa_state()
            if not comparable:  # the robot in a doorway, taking what lies past the door
                continue
            ours, theirs = facts_of_state(scene, now), _named(names, state)
            if ours != theirs:
                diff = ", ".join(sorted(map(str, ours ^ theirs)))
                raise _StepFailedError(direction, index, f"the worlds disagree on {diff}", None)


def _start(scene: Scene, tasks, spec, direction: int) -> SceneEnv:
    env = _env(scene, tasks, spec)
    env.reset(seed=0)
    env.agent_dir = direction
    return env


def _summary(scene: Scene, now: SimState) -> tuple:
    objects = now.objects
    floor = {
        o.cell: o.name
        for o in objects
        if scene.object(o.name).is_movable and not o.carried and o.holder is None
    }
    carried = next((o.name for o in objects if o.carried), None)
    return carried, scene.zone_of(now.agent_cell), floor


def _repairs(scene: Scene, tasks, spec, commands, failure: _StepFailedError):
    """Repaired plans to check, each with its note: the thing on the floor whose removal lets
    the failed command be carried out, taken and dropped before it (just before, or, when the
    hand is full there, before the latest command with the hand free and the agent in the
    thing's zone, else with what the hand holds set down meanwhile and taken again); and a
    drop with no free cell left turned into a put on (or an insert into)
    a holder of the zone, the thing's later take from the floor into a take from there."""
    if failure.seen is None:
        return
    command = commands[failure.index]
    words = command.split(" ", 1)
    if words[0] == "drop":
        yield from _drops_on_holders(scene, commands, failure, words[1])
    failed = _start(scene, tasks, spec, failure.direction)
    try:
        for _ in realize_all(failed, commands[: failure.index]):
            pass
    except RealizationError:  # the prefix ends with a go its take completes: no repair here
        return
    for cell, name in sorted(failure.seen[-1][2].items()):
        trial = copy.deepcopy(failed)
        trial.grid.set(cell[0], cell[1], None)
        try:
            realize(trial, command)
        except (RealizationError, KeyError):
            continue
        zone = scene.zone_of(cell)
        note = f"the {name} at {cell} stood in the way of '{command}': it is taken and set down"
        for index in range(failure.index, -1, -1):
            carried, where, floor = failure.seen[index]
            if carried is None and where == zone and floor.get(cell) == name:
                inserted = (f"take {name}", f"drop {name}")
                yield (*commands[:index], *inserted, *commands[index:]), f"{note} aside first"
                break
        else:  # never there with the hand free: what it holds is set down for the while
            carried, where, floor = failure.seen[failure.index]
            if carried is not None and where == zone and floor.get(cell) == name:
                meanwhile = (f"drop {carried}", f"take {name}", f"drop {name}", f"take {carried}")
                index = failure.index
                yield (
                    (*commands[:index], *meanwhile, *commands[index:]),
                    f"{note} aside, the {carried} set down meanwhile and taken again",
                )
        if words[0] == "go" and zone != failure.seen[failure.index][1]:
            yield from _from_the_doorway(commands, failure, name, note)
        if zone in zones_without_drop(scene):
            yield from _carried_back(commands, failure, cell, name, zone, note)


def _from_the_doorway(commands, failure: _StepFailedError, name: str, note: str):
    """The thing just past the door taken from the doorway, carried back into the zone the
    robot comes from and set down there (the hand emptied there first)."""
    assert failure.seen is not None
    index, carried = failure.index, failure.seen[failure.index][0]
    forth = commands[index]
    back = f"go {OPPOSITE[forth[3:]]}"
    inserted: tuple[str, ...] = (forth, f"take {name}", back, f"drop {name}")
    home = failure.seen[index][1]
    note = note.replace(
        "taken and set down", f"taken from the doorway, carried back to the {home} and set down"
    )
    if carried is None:
        yield (*commands[:index], *inserted, *commands[index:]), note
    else:
        inserted = (f"drop {carried}", *inserted, f"take {carried}")
        yield (
            (*commands[:index], *inserted, *commands[index:]),
            f"{note}, the {carried} set down first and taken again",
        )


def _carried_back(commands, failure: _StepFailedError, cell, name: str, zone, note: str):
    """The thing in the way taken back through the way the robot came into its zone (a
    corridor one cell wide has no cell to set it down aside) and set down in the zone before,
    the hand emptied there first when it holds something and that taken again after."""
    seen, index = failure.seen, failure.index
    assert seen is not None
    carried, where, floor = seen[index]
    if where != zone or floor.get(cell) != name:
        return
    later = next((k for k in range(index + 1, len(commands)) if commands[k] == f"take {name}"), 0)
    if carried is None and later:  # the plan takes it anyway: taken before it is in the way
        moved = (*commands[:index], commands[later], *commands[index:later])
        yield (
            (*moved, *commands[later + 1 :]),
            note.replace(": it is taken and set down", ": it is taken earlier"),
        )
    entered = next(
        (j for j in range(index - 1, -1, -1) if seen[j][1] != zone and commands[j][:3] == "go "),
        None,
    )
    if entered is None:
        return
    forth = commands[entered]
    back = f"go {OPPOSITE[forth[3:]]}"
    note = note.replace(
        "taken and set down", f"taken back to the {seen[entered][1]} and set down there"
    )
    if carried is None:
        inserted: tuple[str, ...] = (f"take {name}", back, f"drop {name}", forth)
        yield (*commands[:index], *inserted, *commands[index:]), note
    else:
        emptied = f"{note}, the {carried} set down there first and taken again"
        if seen[entered][0] == carried:  # set down before the robot first goes in
            inserted = (f"drop {carried}", forth, f"take {name}", back, f"drop {name}")
            inserted += (f"take {carried}",)
            yield (*commands[:entered], *inserted, *commands[entered:]), emptied
        inserted = (back, f"drop {carried}", forth, f"take {name}", back, f"drop {name}")
        inserted += (f"take {carried}", forth)
        yield (*commands[:index], *inserted, *commands[index:]), emptied


def _drops_on_holders(scene: Scene, commands, failure: _StepFailedError, thing: str):
    zone = failure.seen[-1][1] if failure.seen else None
    for holder in scene.holders:
        if scene.zone_of_object(holder.name) != zone:
            continue
        put = (
            f"insert {thing} into {holder.name}"
            if holder.spec.holds == "in"
            else f"put {thing} on {holder.name}"
        )
        later = tuple(
            f"take {thing} from {holder.name}" if c == f"take {thing}" else c
            for c in commands[failure.index + 1 :]
        )
        yield (
            (*commands[: failure.index], put, *later),
            (
                f"no free cell was left to set the {thing} down where it stood in nobody's way: "
                f"it goes {holder.spec.holds} the {holder.name}"
            ),
        )
