"""The Hypothesis settings the property tests share.

``QUICK`` is the suite's run: the same examples every run (derandomized), no example
database, no deadline (a home's search takes what it takes); ``SLOW`` the ``-m slow`` run, new
random examples each time. Each test sets its own ``max_examples`` over them:
``@settings(QUICK, max_examples=40)``.
"""

from __future__ import annotations

from hypothesis import HealthCheck, settings

QUICK = settings(
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[
        HealthCheck.too_slow,
        HealthCheck.data_too_large,
        HealthCheck.filter_too_much,
    ],
)
SLOW = settings(QUICK, derandomize=False)
