"""Paths as the user gives them: a missing file is a FileNotFoundError
before anything else reads it."""

from __future__ import annotations

import errno
import os
from typing import Union

PathLike = Union[str, "os.PathLike[str]"]


def existing(path: PathLike) -> str:
    """`path` as a string, or FileNotFoundError naming it."""
    text = os.fspath(path)
    if not os.path.exists(text):
        raise FileNotFoundError(errno.ENOENT, f"{text}: no such file", text)
    return text
