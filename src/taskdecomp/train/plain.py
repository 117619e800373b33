"""A state of plain values, tensors and arrays as JSON and a dict of tensors: what a
checkpoint holds (:mod:`taskdecomp.train.checkpoint`), no object and no class.

Holds:
    to_plain -- a state as a JSON-able document, its tensors and arrays put in ``tensors``
        by name (``torch.save`` writes them, ``torch.load(weights_only=True)`` reads them).
    from_plain -- the state back from the document and the tensors.

Plain values stay as they are; a tuple, a dict whose keys are not all strings, a tensor and
an array are tagged; anything else is refused (TypeError). An array is kept as its bytes (a
uint8 tensor) with its dtype, shape and memory layout: SB3 hands the policy the image as a
transposed view, and a convolution over another memory layout rounds differently.
"""

from __future__ import annotations

from collections import deque
from typing import Any

import numpy as np
import torch

__all__ = ["from_plain", "to_plain"]


def to_plain(value: Any, tensors: dict[str, torch.Tensor]) -> Any:
    """``value`` as JSON-able data, its tensors and arrays added to ``tensors``."""
    if isinstance(value, torch.Tensor):
        return {"__tensor__": _keep(value.detach().cpu().clone(), tensors)}
    if isinstance(value, np.ndarray):
        if value.dtype.hasobject:
            raise TypeError("a checkpoint holds no array of objects")
        raw = torch.from_numpy(np.ascontiguousarray(value).reshape(-1).view(np.uint8))
        layout = {"dtype": value.dtype.str, "shape": list(value.shape),
                  "strides": list(value.strides)}  # fmt: skip
        return {"__array__": {"name": _keep(raw.clone(), tensors), **layout}}
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, tuple):
        return {"__tuple__": [to_plain(v, tensors) for v in value]}
    if isinstance(value, list | deque):
        return [to_plain(v, tensors) for v in value]
    if isinstance(value, dict):
        if all(isinstance(k, str) and not k.startswith("__") for k in value):
            return {k: to_plain(v, tensors) for k, v in value.items()}
        items = [[to_plain(k, tensors), to_plain(v, tensors)] for k, v in value.items()]
        return {"__items__": items}
    if value is None or isinstance(value, bool | int | float | str):
        return value
    raise TypeError(f"a checkpoint holds no {type(value).__name__}")


def _keep(tensor: torch.Tensor, tensors: dict[str, torch.Tensor]) -> str:
    name = f"t{len(tensors)}"
    tensors[name] = tensor
    return name


def from_plain(value: Any, tensors: dict[str, torch.Tensor]) -> Any:
    """The value :func:`to_plain` made ``value`` of, with the same ``tensors``."""
    if isinstance(value, list):
        return [from_plain(v, tensors) for v in value]
    if not isinstance(value, dict):
        return value
    if "__tensor__" in value:
        return tensors[value["__tensor__"]]
    if "__array__" in value:
        return _array(value["__array__"], tensors)
    if "__tuple__" in value:
        return tuple(from_plain(v, tensors) for v in value["__tuple__"])
    if "__items__" in value:
        return {from_plain(k, tensors): from_plain(v, tensors) for k, v in value["__items__"]}
    return {k: from_plain(v, tensors) for k, v in value.items()}


def _array(ref: dict, tensors: dict[str, torch.Tensor]) -> np.ndarray:
    raw = tensors[ref["name"]].numpy().tobytes()
    array = np.frombuffer(raw, np.dtype(ref["dtype"])).reshape(ref["shape"]).copy()
    return _with_strides(array, tuple(ref["strides"]))


def _with_strides(array: np.ndarray, strides: tuple[int, ...]) -> np.ndarray:
    """``array``'s values laid out in memory as an array of ``strides`` was: axes ordered by
    stride, copied contiguously in that order, viewed back in the original order."""
    if array.ndim < 2 or array.strides == strides:
        return array
    order = sorted(range(array.ndim), key=lambda axis: -strides[axis])
    laid_out = np.ascontiguousarray(array.transpose(order)).transpose(np.argsort(order))
    return laid_out if laid_out.strides == tuple(strides) else array
