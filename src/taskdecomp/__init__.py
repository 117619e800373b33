"""taskdecomp: a person's command to a home robot -> sub-tasks and dense rewards.

The system of Petsanis et al., "Decomposing user-defined tasks in a reinforcement learning
setup using TextWorld" (Frontiers in Robotics and AI, 2023). Importing the package registers
its Gymnasium ids (``taskdecomp/Medium-v0``, ``taskdecomp/Medium-Dense-v0`` and the others):
at once if Gymnasium is loaded, else as soon as it is, so that ``import taskdecomp`` (and
the command line, most of whose commands need no Gymnasium) does not load it.
"""

from __future__ import annotations

import sys
from types import ModuleType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from importlib.machinery import ModuleSpec

__version__ = "0.1.0"

from taskdecomp.errors import TaskdecompError  # noqa: E402

__all__ = ["RunResult", "TaskdecompError", "__version__", "run"]


def __getattr__(name: str):
    """``run`` and ``RunResult`` (:mod:`taskdecomp.executor`), imported when first used."""
    if name in ("run", "RunResult"):
        from taskdecomp import executor

        return getattr(executor, name)
    raise AttributeError(f"module 'taskdecomp' has no attribute {name!r}")


def _register() -> None:
    from taskdecomp.registry import register_envs

    register_envs()


def _hooked(finder, name: str) -> bool:
    """Whether ``finder`` is one of our hooks for ``name``: from this module or from a second
    copy of it (pytest's doctests import a module afresh), whose classes are others."""
    return getattr(type(finder), "TASKDECOMP_HOOK", False) and name == finder.NAME


def _spec_of(hook, name, path, target) -> ModuleSpec | None:
    """The spec the other finders of ``sys.meta_path`` give ``name``."""
    for finder in sys.meta_path:
        if _hooked(finder, hook.NAME) or not hasattr(finder, "find_spec"):
            continue
        spec = finder.find_spec(name, path, target)
        if spec is not None:
            return spec
    return None


class _OnImport:
    """A finder of ``sys.meta_path`` (importlib.abc's protocol; not its class, whose import
    costs more than the rest of this module) that finds nothing itself: for the module
    ``NAME`` it hands on the spec the other finders give, its loader's ``exec_module``
    wrapped by :meth:`run`."""

    NAME = ""
    TASKDECOMP_HOOK = True

    def find_spec(self, name, path=None, target=None) -> ModuleSpec | None:
        if name != self.NAME:
            return None
        spec = _spec_of(self, name, path, target)
        loader = spec.loader if spec is not None else None
        if loader is None or not hasattr(loader, "exec_module"):
            return spec
        execute = loader.exec_module
        loader.exec_module = lambda module: self.run(execute, module)  # type: ignore[method-assign]
        return spec

    def leave(self) -> None:
        if self in sys.meta_path:
            sys.meta_path.remove(self)

    def run(self, execute, module) -> None:
        raise NotImplementedError


class _RegisterWithGymnasium(_OnImport):
    """Registers our ids once Gymnasium's module has run, then leaves ``sys.meta_path``."""

    NAME = "gymnasium"

    def run(self, execute, module) -> None:
        execute(module)
        self.leave()
        _register()


class _DefaultLogicFromCache(_OnImport):
    """For ``textworld.generator.data``, whose import parses TextWorld's default knowledge
    base: runs the module with ``GameLogic.load`` reading the parsed logic from the cache
    folder (:func:`taskdecomp.abstraction.default_logic.load_kept`), and restores it after."""

    NAME = "textworld.generator.data"

    def run(self, execute, module) -> None:
        self.leave()
        from textworld.logic import GameLogic

        from taskdecomp.abstraction.default_logic import load_kept

        own = GameLogic.__dict__["load"]
        parse = GameLogic.load
        GameLogic.load = classmethod(lambda cls, paths: load_kept(GameLogic, parse, paths))
        try:
            execute(module)
        finally:
            GameLogic.load = own


class _RunWhenUsed(ModuleType):
    """A module whose code has not run yet: it runs on the first attribute asked of it that
    the import system has not set (``__spec__``, ``__name__`` and the like are there;
    ``__path__`` is held back, so that importing a submodule runs the package first)."""

    def __getattr__(self, name: str):
        state = self.__dict__.pop("_taskdecomp_pending", None)
        if state is None:  # already run (or running): a missing attribute
            raise AttributeError(f"module {self.__name__!r} has no attribute {name!r}")
        loader, path = state
        self.__class__ = ModuleType  # type: ignore[assignment]
        if path is not None:
            self.__path__ = path
        loader.exec_module(self)
        return getattr(self, name)


class _NetworkxWhenUsed(_OnImport):
    """For ``networkx``, which MiniGrid's package imports for an env of its own and a plan
    never uses (a third of a cold plan's imports): its code runs when it is first used
    (:class:`_RunWhenUsed`). Leaves ``sys.meta_path`` once it has run."""

    NAME = "networkx"

    def run(self, execute, module) -> None:
        self.leave()
        path = module.__dict__.pop("__path__", None)
        module.__dict__["_taskdecomp_pending"] = (_Executes(execute), path)
        module.__class__ = _RunWhenUsed


class _Executes:
    """The loader's ``exec_module`` as a loader (what :class:`_RunWhenUsed` calls)."""

    def __init__(self, execute) -> None:
        self.exec_module = execute


if "gymnasium" in sys.modules:
    _register()
elif not any(_hooked(f, _RegisterWithGymnasium.NAME) for f in sys.meta_path):
    sys.meta_path.insert(0, _RegisterWithGymnasium())
if "textworld.generator.data" not in sys.modules and not any(
    _hooked(f, _DefaultLogicFromCache.NAME) for f in sys.meta_path
):
    sys.meta_path.insert(0, _DefaultLogicFromCache())
if "networkx" not in sys.modules and not any(
    _hooked(f, _NetworkxWhenUsed.NAME) for f in sys.meta_path
):
    sys.meta_path.insert(0, _NetworkxWhenUsed())
