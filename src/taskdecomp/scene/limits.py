"""What a scene file may be: its size, its map's size, YAML without surprises.

Holds:
    MAX_BYTES, MAX_CELLS -- the default limits on a file's bytes and a map's cells; the
        environment variables MAX_BYTES_VARIABLE and MAX_CELLS_VARIABLE raise them.
    check_size -- refuse a file over the byte limit, before it is read.
    SceneLoader -- PyYAML's safe loader reading booleans as YAML 1.2 does.
    read_fast -- a scene's YAML (its nodes and its data) read by libyaml's parser with the
        same resolvers, where PyYAML has it and the text reads without an error or an anchor.
"""

from __future__ import annotations

import re

import yaml

from taskdecomp.files import size_limit
from taskdecomp.scene.errors import SceneSyntaxError

__all__ = ["MAX_BYTES", "MAX_CELLS", "SceneLoader", "check_size", "read_fast"]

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


class SceneLoader(yaml.SafeLoader):
    """YAML 1.2 booleans: only true/false. PyYAML's YAML 1.1 reads the key 'on' (as in
    'on: table') and the words yes/no/off as booleans."""


SceneLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
SceneLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)


_C_LOADER = getattr(yaml, "CSafeLoader", None)


class _FastSceneLoader(_C_LOADER or yaml.SafeLoader):  # type: ignore[misc]
    """SceneLoader's resolvers on libyaml's parser (about ten times as fast)."""


_FastSceneLoader.yaml_implicit_resolvers = SceneLoader.yaml_implicit_resolvers


def read_fast(text: str) -> tuple[yaml.Node, object] | None:
    """(the root node, the data) of ``text`` by libyaml, or None where PyYAML has no libyaml,
    the text has an anchor or an alias, or it does not read: the pure-Python reader then says
    what is wrong, in its words and lines."""
    if _C_LOADER is None:
        return None
    try:
        for event in yaml.parse(text, Loader=_FastSceneLoader):
            if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
                return None
        root = yaml.compose(text, Loader=_FastSceneLoader)
        return root, yaml.load(text, Loader=_FastSceneLoader)
    except yaml.YAMLError:
        return None
