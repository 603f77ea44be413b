"""The one error type of the DAVE-ML reader: file, line, element, what is wrong."""

from __future__ import annotations


class DavemlError(ValueError):
    """A DAVE-ML file uses something the reader does not support, or is invalid.

    The message reads `FILE:LINE: <element>: what is wrong`, so editors and
    terminals can jump to it.
    """

    def __init__(self, file: str, line: int, element: str, message: str) -> None:
        self.file, self.line, self.element, self.detail = file, line, element, message
        super().__init__(f"{file}:{line}: <{element}>: {message}")
