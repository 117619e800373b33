"""Scene files: the bundled scenes as the paper draws them, and every bad input named."""

from __future__ import annotations

import pytest

from taskdecomp.scene import (
    SceneError,
    SceneFieldError,
    SceneMapError,
    SceneObjectError,
    SceneRoomError,
    SceneSyntaxError,
    bundled_scenes,
    load_scene,
)

MEDIUM = """\
name: medium
description: Two rooms joined by a door; the apple is in the closed fridge.
map: |
  ######
  #@.#F#
  #..#.#
  #..D.#
  #.T#.#
  ######
rooms:
  living room: [1, 1]
  kitchen: [4, 1]
objects:
  D: {name: door, kind: door, state: closed, color: yellow}
  F: {name: fridge, kind: container, state: closed, color: blue}
  T: {name: table, kind: support, color: purple}
  apple: {kind: movable, in: fridge, color: red}
agent: {direction: random}
task: {object: apple, support: table, room: living room}
"""
MAP_LINE = 4  # line of the map's first row in MEDIUM


def test_bundled_scenes_are_the_papers_three():
    assert bundled_scenes() == ["easy", "hard", "medium"]


def test_bundled_maps_are_the_seed_codes_layouts():
    assert load_scene("easy").map_rows == ("#####", "#@.A#", "#...#", "#T..#", "#####")
    assert load_scene("medium").map_rows == (
        "######",
        "#@.#F#",
        "#..#.#",
        "#..D.#",
        "#.T#.#",
        "######",
    )
    assert load_scene("hard").map_rows == (
        "#######",
        "#@.K#F#",
        "#...#.#",
        "#...#.#",
        "#...L.#",
        "#.T.#.#",
        "#######",
    )


def test_medium_rooms_doors_and_objects():
    scene = load_scene("medium")
    assert [room.name for room in scene.rooms] == ["living room", "kitchen"]
    assert scene.room("kitchen").cells == {(4, 1), (4, 2), (4, 3), (4, 4)}
    assert len(scene.room("living room").cells) == 8
    (door,) = scene.doors
    assert door.cell == (3, 3)
    assert door.rooms == ("living room", "kitchen")
    assert door.sides == ("east", "west")  # the living room's east wall, the kitchen's west
    apple = scene.object("apple")
    assert (apple.holder, apple.relation, apple.cell) == ("fridge", "in", (4, 1))
    assert scene.object("fridge").state == "closed"
    assert scene.room_of((2, 4)) == "living room"
    assert scene.room_of((3, 3)) is None
    assert scene.agent_cell == (1, 1) and scene.agent_direction is None
    assert scene.task == {"object": "apple", "support": "table", "room": "living room"}


def test_hard_has_a_locked_door_and_its_key():
    scene = load_scene("hard")
    assert scene.object("door").state == "locked"
    assert scene.object("key").kind == "key"
    assert scene.object("key").color == scene.object("door").color
    assert scene.door("door").rooms == ("living room", "kitchen")


def test_fixed_direction_and_a_file_path(tmp_path):
    path = tmp_path / "home.yaml"
    path.write_text(MEDIUM.replace("direction: random", "direction: north"))
    scene = load_scene(path)
    assert scene.agent_direction == 3
    assert scene.source == path


def _load_bad(tmp_path, text: str, error: type[SceneError]) -> SceneError:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(error) as caught:
        load_scene(path)
    assert str(path) in str(caught.value)
    return caught.value


def _edit(old: str, new: str) -> str:
    assert old in MEDIUM
    return MEDIUM.replace(old, new, 1)


def test_letter_without_legend_names_the_map_line(tmp_path):
    error = _load_bad(tmp_path, _edit("#..#.#", "#..#X#"), SceneMapError)
    assert error.line == MAP_LINE + 2 and "letter 'X'" in str(error)
    assert "Add 'X:" in str(error)


def test_object_on_outer_wall(tmp_path):
    error = _load_bad(
        tmp_path,
        _edit("  ######\n  #@", "  ####F#\n  #@").replace("#@.#F#", "#@.#.#"),
        SceneObjectError,
    )
    assert error.line == MAP_LINE and "outer wall" in str(error)


def test_door_not_between_two_rooms(tmp_path):
    text = _edit("#..D.#", "#.D#.#")
    error = _load_bad(tmp_path, text, SceneObjectError)
    assert error.line == MAP_LINE + 3 and "not between two rooms" in str(error)


def test_room_with_no_name(tmp_path):
    error = _load_bad(tmp_path, _edit("  kitchen: [4, 1]\n", ""), SceneRoomError)
    assert "has no name" in str(error) and "[4, 1]" in str(error)


def test_room_with_two_names(tmp_path):
    error = _load_bad(
        tmp_path,
        _edit("  kitchen: [4, 1]\n", "  kitchen: [4, 1]\n  pantry: [4, 2]\n"),
        SceneRoomError,
    )
    assert error.field == "rooms.pantry" and "already named 'kitchen'" in str(error)
    assert error.line == 13


def test_room_named_by_a_wall(tmp_path):
    error = _load_bad(tmp_path, _edit("kitchen: [4, 1]", "kitchen: [3, 1]"), SceneRoomError)
    assert "is a wall" in str(error) and error.field == "rooms.kitchen"


def test_name_used_twice_by_objects(tmp_path):
    error = _load_bad(tmp_path, _edit("name: table", "name: fridge"), SceneObjectError)
    assert "already used by objects.F" in str(error) and error.field == "objects.T.name"


def test_name_used_twice_as_a_yaml_key(tmp_path):
    text = _edit("  kitchen: [4, 1]\n", "  kitchen: [4, 1]\n  kitchen: [4, 2]\n")
    error = _load_bad(tmp_path, text, SceneFieldError)
    assert error.line == 13 and "used twice (first on line 12)" in str(error)


def test_contents_of_the_wrong_kind(tmp_path):
    error = _load_bad(tmp_path, _edit("in: fridge", "in: table"), SceneObjectError)
    assert "'table' is a support, not a container" in str(error)
    assert error.field == "objects.apple.in" and error.line == 17


def test_in_a_container_that_does_not_exist(tmp_path):
    error = _load_bad(tmp_path, _edit("in: fridge", "in: fridgee"), SceneObjectError)
    assert "no object named 'fridgee'" in str(error) and "Did you mean 'fridge'" in str(error)


def test_a_holder_that_does_not_exist_is_offered_only_holders_of_its_kind(tmp_path):
    # once offered every name, the apple itself and the table for an 'in:'
    error = _load_bad(tmp_path, _edit("in: fridge", "in: shelf"), SceneObjectError)
    assert str(error).endswith("no object named 'shelf'. Allowed: fridge")
    error = _load_bad(tmp_path, _edit("in: fridge", "on: shelf"), SceneObjectError)
    assert str(error).endswith("no object named 'shelf'. Allowed: table")


def test_locked_door_without_its_key(tmp_path):
    error = _load_bad(
        tmp_path,
        _edit("state: closed, color: yellow", "state: locked, color: yellow"),
        SceneObjectError,
    )
    assert "no yellow key" in str(error) and error.field == "objects.D.state"


def test_no_agent(tmp_path):
    error = _load_bad(tmp_path, _edit("#@.#F#", "#..#F#"), SceneMapError)
    assert "no agent" in str(error)


def test_two_agents(tmp_path):
    error = _load_bad(tmp_path, _edit("#..#.#", "#.@#.#"), SceneMapError)
    assert "second agent" in str(error) and error.line == MAP_LINE + 2


def test_ragged_map(tmp_path):
    error = _load_bad(tmp_path, _edit("#..#.#", "#..#.##"), SceneMapError)
    assert "ragged" in str(error) and error.line == MAP_LINE + 2


def test_map_not_closed_by_walls(tmp_path):
    error = _load_bad(tmp_path, _edit("#..#.#", "...#.#"), SceneMapError)
    assert "not closed by walls" in str(error) and error.line == MAP_LINE + 2


def test_unknown_kind_with_did_you_mean(tmp_path):
    error = _load_bad(tmp_path, _edit("kind: container", "kind: contaner"), SceneObjectError)
    assert "unknown kind 'contaner'" in str(error) and "Did you mean 'container'" in str(error)
    assert error.field == "objects.F.kind" and error.line == 15


def test_unknown_field_with_did_you_mean(tmp_path):
    error = _load_bad(tmp_path, _edit("color: purple", "colour: purple"), SceneFieldError)
    assert error.field == "objects.T.colour" and "Did you mean 'color'" in str(error)


def test_unknown_top_level_field(tmp_path):
    error = _load_bad(tmp_path, _edit("rooms:", "room:"), SceneFieldError)
    assert error.field == "room" and "Did you mean 'rooms'" in str(error) and error.line == 10


def test_not_yaml(tmp_path):
    error = _load_bad(tmp_path, "map: [unclosed\nrooms: {", SceneSyntaxError)
    assert "not valid YAML" in str(error) and error.line is not None


def test_not_a_mapping(tmp_path):
    error = _load_bad(tmp_path, "- just\n- a list\n", SceneSyntaxError)
    assert "mapping of fields" in str(error)


def test_unknown_color_and_state(tmp_path):
    error = _load_bad(tmp_path, _edit("color: red", "color: pink"), SceneObjectError)
    assert "unknown color 'pink'" in str(error)
    error = _load_bad(
        tmp_path,
        _edit("kind: container, state: closed", "kind: container, state: locked"),
        SceneObjectError,
    )
    assert "a container cannot be 'locked'" in str(error)


def test_unknown_scene_name_lists_the_bundled_ones():
    with pytest.raises(SceneError, match="easy, hard, medium"):
        load_scene("mediun")


def test_on_a_support_is_read_as_the_word_on_not_a_yaml_boolean():
    text = MEDIUM.replace(
        "apple: {kind: movable, in: fridge, color: red}", "apple: {kind: movable, on: table}"
    )
    apple = load_scene_text(text).object("apple")
    assert (apple.relation, apple.holder, apple.cell) == ("on", "table", (2, 4))


def load_scene_text(text: str):
    from taskdecomp.scene import parse_scene

    return parse_scene(text)
