"""The exception every taskdecomp error derives from.

Each error names the place at fault (file, line, field) and what would fix it, so the
command line can print it as it is and exit non-zero.
"""

from __future__ import annotations

__all__ = ["TaskdecompError"]


class TaskdecompError(Exception):
    """Base class of the errors taskdecomp raises on bad input."""
