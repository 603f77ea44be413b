"""XML → a small element tree that keeps each element's line (expat's locator).

ElementTree drops line numbers; every error of the reader must name one, so
the tree is built here from expat events. Namespaces are dropped from tags
(DAVE-ML and MathML names do not collide); comments and processing
instructions are not elements and are not kept.
"""

from __future__ import annotations

import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

from .errors import DavemlError


@dataclass
class Element:
    """One XML element: local tag name, attributes, children, text, where it starts."""

    tag: str
    attributes: dict[str, str]
    line: int
    file: str
    children: list["Element"] = field(default_factory=list)
    text: str = ""

    def error(self, message: str) -> DavemlError:
        return DavemlError(self.file, self.line, self.tag, message)

    def find(self, tag: str) -> "Element | None":
        for child in self.children:
            if child.tag == tag:
                return child
        return None

    def find_all(self, tag: str) -> Iterator["Element"]:
        return (child for child in self.children if child.tag == tag)

    def required(self, name: str) -> str:
        value = self.attributes.get(name)
        if value is None:
            raise self.error(f"the attribute {name!r} is required")
        return value

    def only(self, allowed: set[str], metadata: set[str] = frozenset()) -> None:
        """Every child is one of `allowed` or an element of documentation only
        (`metadata`); anything else is unsupported, never skipped."""
        for child in self.children:
            if child.tag not in allowed and child.tag not in metadata:
                raise child.error(f"is not supported inside <{self.tag}> (supported: "
                                  f"{', '.join(sorted(allowed | metadata))}; see docs/daveml.md)")


def _local(name: str) -> str:
    return name.rsplit(" ", 1)[-1]


def parse_text(text: bytes, file: str) -> Element:
    parser = xml.parsers.expat.ParserCreate(namespace_separator=" ")
    stack: list[Element] = []
    root: list[Element] = []

    def start(name: str, attributes: dict[str, str]) -> None:
        element = Element(_local(name), {_local(k): v for k, v in attributes.items()},
                          parser.CurrentLineNumber, file)
        (stack[-1].children if stack else root).append(element)
        stack.append(element)

    def end(name: str) -> None:
        stack.pop()

    def characters(data: str) -> None:
        if stack:
            stack[-1].text += data

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = characters
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as error:
        raise DavemlError(file, error.lineno, "xml", f"not well-formed XML: "
                          f"{xml.parsers.expat.ErrorString(error.code)} (column {error.offset + 1})") from None
    return root[0]


def parse_file(path: Path) -> Element:
    try:
        data = path.read_bytes()
    except OSError as error:
        raise DavemlError(str(path), 0, "file", f"cannot be read: {error.strerror}") from None
    root = parse_text(data, str(path))
    if root.tag != "DAVEfunc":
        raise root.error("the root element must be <DAVEfunc> (DAVE-ML 2.0)")
    return root
