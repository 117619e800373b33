"""Tasks: what the user asks for, as (object, support, room), from a menu, flags or text."""

from taskdecomp.task.menu import ask_tasks
from taskdecomp.task.model import Task, TaskError, default_task, default_tasks, make_task
from taskdecomp.task.text import Reading, parse_command, parse_text, task_of
from taskdecomp.task.words import CommandError

__all__ = [
    "CommandError",
    "Reading",
    "Task",
    "TaskError",
    "ask_tasks",
    "default_task",
    "default_tasks",
    "make_task",
    "parse_command",
    "parse_text",
    "task_of",
]
