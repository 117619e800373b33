"""Formal checks: the scene's assumptions A1-A4, Theorem 1 for the instance (the optimum any
policy can reach), and the abstraction's faithfulness."""

from taskdecomp.verify.checks import Check, VerifyReport, verify
from taskdecomp.verify.dfa import DFAState, SceneDFA
from taskdecomp.verify.search import SearchFailure, Solution, returns_of, solve

__all__ = [
    "Check",
    "DFAState",
    "SceneDFA",
    "SearchFailure",
    "Solution",
    "VerifyReport",
    "returns_of",
    "solve",
    "verify",
]
