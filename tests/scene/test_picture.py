"""``taskdecomp show``'s floor plan: kinds drawn apart and named, furniture over several
cells drawn once, and ``--plan``'s route with its sub-tasks numbered."""

from __future__ import annotations

from pathlib import Path

from matplotlib.colors import to_hex
from PIL import Image

from taskdecomp.cli import main
from taskdecomp.scene import load_scene
from taskdecomp.scene.picture import FURNITURE, THINGS, Route, draw_scene, look_of

APARTMENT = Path(__file__).parents[1] / "data" / "homes" / "apartment.yaml"


def test_kinds_look_apart_and_every_kind_asked_for_has_its_own_look():
    scene = load_scene(APARTMENT)
    looks = {obj.name: look_of(obj) for obj in scene.objects}
    assert looks["bed"].name == "bed" and looks["sofa"].name == "sofa"
    assert looks["bedside drawer"].name == "drawer" and looks["wardrobe"].name == "wardrobe"
    assert looks["fridge"].name == "fridge" and looks["table"].name == "table"
    assert looks["apple"].name == "apple" and looks["book"].name == "book"
    assert looks["study key"].name == "key" and looks["mug"].name == "mug"
    furniture = [(colour, hatch) for _, _, colour, hatch in FURNITURE]
    assert len(set(furniture)) == len(furniture)
    markers = [marker for _, _, marker in THINGS]
    assert len(set(markers)) == len(markers)


def test_the_plan_names_every_object_draws_a_piece_once_and_has_a_legend():
    scene = load_scene(APARTMENT)
    figure = draw_scene(scene, direction=0)
    [axis] = figure.axes
    texts = " ".join(text.get_text() for text in axis.texts)
    for obj in scene.objects:
        if not obj.spec.door:
            assert obj.name in texts
    for room in scene.rooms:
        assert room.name in texts
    sofa = scene.object("sofa")
    assert len(sofa.covers) == 2
    colour = look_of(sofa).colour
    pieces = [p for p in axis.patches if to_hex(p.get_facecolor()) == colour]
    assert len(pieces) == 1  # one patch over both cells
    assert pieces[0].get_width() > 1.5
    labels = {t.get_text() for legend in figure.subfigs[1].legends for t in legend.get_texts()}
    assert {"bed", "sofa", "drawer", "wardrobe", "fridge", "table", "apple", "book", "key",
            "mug", "door (locked)", "robot (start)"} <= labels  # fmt: skip


def test_a_route_numbers_its_sub_tasks_where_they_are_done():
    scene = load_scene("medium")
    route = Route(((1, 1), (2, 1), (2, 2)), (0, 0, 1), (((2, 1), (3, 1)), ((2, 2), (2, 3))),
                  ("open door", "take apple"))  # fmt: skip
    figure = draw_scene(scene, 0, route, "a route")
    [axis] = figure.axes
    assert {"1", "2"} <= {text.get_text() for text in axis.texts}
    labels = [t.get_text() for legend in figure.subfigs[1].legends for t in legend.get_texts()]
    assert "1. open door" in labels and "2. take apple" in labels


def test_show_plan_writes_the_route_with_numbered_steps(tmp_path, capsys):
    out = tmp_path / "plan.png"
    assert main(["show", "medium", "--plan", "put the apple on the table", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "  1. open door" in printed and "  4. put apple on table" in printed
    assert Image.open(out).size[0] <= 800
    default = tmp_path / "default.png"
    assert main(["show", "medium", "--plan", "--out", str(default)]) == 0
    assert "  4. put apple on table" in capsys.readouterr().out
