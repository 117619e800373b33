"""The simulator's DFA G (Definition 3) as a pure function, for exhaustive search.

Holds:
    SceneDFA -- states as plain tuples and ``step(state, action)``, with the semantics of
        SceneEnv (MiniGrid's movement, pickup, drop and toggle, plus containers and supports);
        ``tests/verify`` checks the two agree step by step on random rollouts.
    DFAState -- (agent cell, direction, carried movable, floor cells of the movables, items of
        each holder, status of each door and container).

Searching the real env would mean copying it for every state; this model is the same
automaton written so that a state costs a tuple.
"""

from __future__ import annotations

from typing import NamedTuple

from taskdecomp.ltl.task_spec import TaskSpec
from taskdecomp.scene.geometry import STEPS
from taskdecomp.scene.model import DIRECTIONS, Cell, Scene
from taskdecomp.simulator.env import HomeActions, SceneEnv
from taskdecomp.simulator.state import ObjectState
from taskdecomp.task.model import Task

__all__ = ["DFAState", "SceneDFA"]

VECTORS = [STEPS[name] for name in DIRECTIONS]


class DFAState(NamedTuple):
    agent: Cell
    direction: int
    carrying: int  # index into SceneDFA.movables, -1 for empty hands
    floor: tuple[Cell | None, ...]  # per movable: its floor cell, None if carried or held
    held: tuple[tuple[int, ...], ...]  # per holder: movable indices, the last on top
    status: tuple[str, ...]  # per door and container: open, closed or locked
    spec: int = 0  # the task spec's automaton state (0 and unused without a spec)


class SceneDFA:
    """The automaton of one scene and task; with a task spec (other than one final-state
    objective, which is the task itself), its product with the spec's automaton: a step
    that would break the spec leaves the state as it was (the constraint shield; without the
    shield such a step ends the episode, a failure, so no solution takes it either way)."""

    def __init__(self, scene: Scene, task: Task, spec: TaskSpec | None = None) -> None:
        self.scene, self.task = scene, task
        single = spec is not None and spec.reach is not None and len(spec.reach) == 1
        self.spec = None if single else spec
        self.movables = [o for o in scene.objects if o.is_movable]
        self.holders = list(scene.holders)
        self.switches = [o for o in scene.objects if o.spec.opens]
        self.movable_index = {o.name: i for i, o in enumerate(self.movables)}
        self.holder_index = {o.name: i for i, o in enumerate(self.holders)}
        self.switch_index = {o.name: i for i, o in enumerate(self.switches)}
        self.holder_at = {c: i for i, o in enumerate(self.holders) for c in o.covers}
        self.door_at = {o.cell: self.switch_index[o.name] for o in scene.door_objects}
        self.container_switch = {
            i: self.switch_index[o.name] for i, o in enumerate(self.holders) if o.spec.opens
        }
        self.goal_support = self.holder_index[task.support]
        self.goal_object = self.movable_index[task.object]
        self.bounds: dict = {}  # verify's search bounds, one per sub-task list (Bound.of)
        self._tests = [self._test(atom) for atom in self.spec.automaton.atoms] if self.spec else []

    def _test(self, atom):
        p, args = atom.predicate, atom.args
        if p in ("on", "in"):
            m, h = self.movable_index[args[0]], self.holder_index[args[1]]
            return lambda s: m in s.held[h]
        if p in ("open", "closed"):
            i, want = self.switch_index[args[0]], p == "open"
            return lambda s: (s.status[i] == "open") == want
        if p == "holding":
            m = self.movable_index[args[0]]
            return lambda s: s.carrying == m
        room = args[0]
        return lambda s: self.scene.room_of(s.agent) == room

    def letter(self, state: DFAState) -> int:
        """The spec's atoms that hold in ``state``, as a bit mask."""
        return sum(1 << i for i, test in enumerate(self._tests) if test(state))

    # -- states ---------------------------------------------------------------------------

    def start_states(self) -> list[DFAState]:
        """One start state per direction the scene allows."""
        floor = tuple(o.cell if o.holder is None else None for o in self.movables)
        held = tuple(
            tuple(self.movable_index[m.name] for m in self.movables if m.holder == h.name)
            for h in self.holders
        )
        status = tuple(str(o.state) for o in self.switches)
        directions = (
            range(4) if self.scene.agent_direction is None else [self.scene.agent_direction]
        )
        states = [DFAState(self.scene.agent_cell, d, -1, floor, held, status) for d in directions]
        if self.spec is not None:
            states = [s._replace(spec=self.spec.automaton.start(self.letter(s))) for s in states]
        return states

    def from_env(self, env: SceneEnv) -> DFAState:
        """The DFA state of a SceneEnv (for the agreement tests)."""
        state = env.dfa_state()
        floor = tuple(
            None if (s := state.object(m.name)).carried or s.holder else s.cell
            for m in self.movables
        )
        held = tuple(
            tuple(self.movable_index[item.name] for item in env._holder(h.name).items)  # type: ignore[attr-defined]
            for h in self.holders
        )
        status = tuple(str(state.object(o.name).status) for o in self.switches)
        carrying = self.movable_index[state.carrying] if state.carrying else -1
        q = env.spec_state if self.spec is not None else 0
        return DFAState(state.agent_cell, state.agent_direction, carrying, floor, held, status, q)

    def object_state(self, state: DFAState, name: str) -> ObjectState:
        """o_i of one object in ``state``, as SceneEnv.object_state gives it."""
        obj = self.scene.object(name)
        carried, holder, cell, status = False, None, obj.cell, None
        if name in self.movable_index:
            index = self.movable_index[name]
            if state.carrying == index:
                carried, cell = True, state.agent
            elif (floor := state.floor[index]) is not None:
                cell = floor
            else:
                h = next(i for i, items in enumerate(state.held) if index in items)
                holder, cell = self.holders[h].name, self.holders[h].cell
        if name in self.switch_index:
            status = state.status[self.switch_index[name]]
        return ObjectState(name, obj.kind, cell, self.scene.room_of(cell), status, carried, holder)

    def is_goal(self, state: DFAState) -> bool:
        """Definition 8: the object on (in) the support and the agent in the task's room;
        with a spec, its automaton accepts."""
        if self.spec is not None:
            return state.spec in self.spec.automaton.accepting
        return self.goal_object in state.held[self.goal_support] and (
            self.scene.room_of(state.agent) == self.task.room
        )

    # -- transitions ----------------------------------------------------------------------

    def _blocked(self, state: DFAState, cell: Cell) -> bool:
        if cell in self.scene.walls or cell in self.holder_at or cell in state.floor:
            return True
        door = self.door_at.get(cell)
        return door is not None and state.status[door] != "open"

    def step(self, state: DFAState, action: int) -> DFAState:
        """delta_g(x, sigma), and the spec's automaton on the new state."""
        after = self._move(state, action)
        if self.spec is None or after == state:
            return after
        automaton = self.spec.automaton
        q = automaton.step(state.spec, self.letter(after))
        return state if q == automaton.dead else after._replace(spec=q)

    def _move(self, state: DFAState, action: int) -> DFAState:
        agent, direction = state.agent, state.direction
        if action == HomeActions.left:
            return state._replace(direction=(direction - 1) % 4)
        if action == HomeActions.right:
            return state._replace(direction=(direction + 1) % 4)
        dx, dy = VECTORS[direction]
        ahead = (agent[0] + dx, agent[1] + dy)
        if action == HomeActions.forward:
            return state if self._blocked(state, ahead) else state._replace(agent=ahead)
        if action == HomeActions.pickup:
            return self._pickup(state, ahead)
        if action == HomeActions.drop:
            return self._drop(state, ahead)
        if action == HomeActions.toggle:
            return self._toggle(state, ahead)
        raise ValueError(f"unknown action {action}")

    def _is_open_holder(self, state: DFAState, h: int) -> bool:
        switch = self.container_switch.get(h)
        return switch is None or state.status[switch] == "open"

    def _pickup(self, state: DFAState, ahead: Cell) -> DFAState:
        if state.carrying != -1:
            return state
        if ahead in state.floor:
            index = state.floor.index(ahead)
            floor = state.floor[:index] + (None,) + state.floor[index + 1 :]
            return state._replace(carrying=index, floor=floor)
        h = self.holder_at.get(ahead)
        if h is not None and state.held[h] and self._is_open_holder(state, h):
            items = state.held[h]
            held = state.held[:h] + (items[:-1],) + state.held[h + 1 :]
            return state._replace(carrying=items[-1], held=held)
        return state

    def _drop(self, state: DFAState, ahead: Cell) -> DFAState:
        index = state.carrying
        if index == -1:
            return state
        h = self.holder_at.get(ahead)
        if h is not None:
            if not self._is_open_holder(state, h):
                return state
            held = state.held[:h] + (state.held[h] + (index,),) + state.held[h + 1 :]
            return state._replace(carrying=-1, held=held)
        if ahead in self.scene.walls or ahead in self.door_at or ahead in state.floor:
            return state
        floor = state.floor[:index] + (ahead,) + state.floor[index + 1 :]
        return state._replace(carrying=-1, floor=floor)

    def _toggle(self, state: DFAState, ahead: Cell) -> DFAState:
        switch = self.door_at.get(ahead)
        if switch is None:
            h = self.holder_at.get(ahead)
            switch = self.container_switch.get(h) if h is not None else None
        if switch is None:
            return state
        current = state.status[switch]
        if current == "locked":
            key = self.movables[state.carrying] if state.carrying != -1 else None
            if key is None or not key.spec.unlocks or key.color != self.switches[switch].color:
                return state
            new = "open"
        else:
            new = "closed" if current == "open" else "open"
        return state._replace(status=state.status[:switch] + (new,) + state.status[switch + 1 :])
