"""Scenes: the home as a YAML file (ASCII map, rooms, doors, objects) and its checks."""

from taskdecomp.scene.loader import (
    SceneError,
    SceneFieldError,
    SceneMapError,
    SceneObjectError,
    SceneRoomError,
    SceneSyntaxError,
    bundled_scenes,
    load_scene,
    parse_scene,
)
from taskdecomp.scene.model import COLORS, DIRECTIONS, KINDS, Cell, Door, Room, Scene, SceneObject

__all__ = [
    "COLORS",
    "DIRECTIONS",
    "KINDS",
    "Cell",
    "Door",
    "Room",
    "Scene",
    "SceneError",
    "SceneFieldError",
    "SceneMapError",
    "SceneObject",
    "SceneObjectError",
    "SceneRoomError",
    "SceneSyntaxError",
    "bundled_scenes",
    "load_scene",
    "parse_scene",
]
