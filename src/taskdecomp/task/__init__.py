"""Tasks: what the user asks for, as (object, support, room)."""

from taskdecomp.task.model import Task, TaskError, default_task, make_task

__all__ = ["Task", "TaskError", "default_task", "make_task"]
