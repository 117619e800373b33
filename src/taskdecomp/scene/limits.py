"""What a scene file may be: its size, its map's size, YAML without surprises.

Holds:
    MAX_BYTES, MAX_CELLS -- the default limits on a file's bytes and a map's cells; the
        environment variables MAX_BYTES_VARIABLE and MAX_CELLS_VARIABLE raise them.
    check_size -- refuse a file over the byte limit, before it is read.
    SceneLoader -- the one YAML loader's resolvers (taskdecomp.inputs.YamlLoader): booleans
        as YAML 1.2 reads them. A scene file is read by taskdecomp.inputs.load_yaml, by
        libyaml where it can.
"""

from __future__ import annotations

from taskdecomp.files import size_limit
from taskdecomp.inputs import YamlLoader
from taskdecomp.scene.errors import SceneSyntaxError

__all__ = ["MAX_BYTES", "MAX_CELLS", "SceneLoader", "check_size"]

#: a scene file's size and its map's cells at most, unless these environment variables say more
MAX_BYTES_VARIABLE, MAX_CELLS_VARIABLE = "TASKDECOMP_MAX_SCENE_BYTES", "TASKDECOMP_MAX_MAP_CELLS"
MAX_BYTES, MAX_CELLS = 1_000_000, 40_000


def check_size(size: int, file: str) -> None:
    limit = size_limit(MAX_BYTES_VARIABLE, MAX_BYTES)
    if size > limit:
        raise SceneSyntaxError(
            f"the file has {size:,} bytes, more than the {limit:,} a scene file may have",
            file=file,
            fix=f"A home fits in far less; set {MAX_BYTES_VARIABLE} to raise the limit",
        )


#: the YAML loader of scene files: YAML 1.2 booleans (true/false only)
SceneLoader = YamlLoader
