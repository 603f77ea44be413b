"""The examples of docs/python.md and of the package's docstrings, run as
doctests from the repository's root (their paths are relative to it)."""

import doctest
import os

import flightgen
from conftest import ROOT


def run_in_root(test):
    previous = os.getcwd()
    os.chdir(ROOT)
    try:
        return test()
    finally:
        os.chdir(previous)


def test_docs_python_md_examples_hold():
    result = run_in_root(
        lambda: doctest.testfile(str(ROOT / "docs" / "python.md"), module_relative=False)
    )
    assert result.attempted > 20 and result.failed == 0


def test_package_docstring_examples_hold():
    result = run_in_root(lambda: doctest.testmod(flightgen))
    assert result.attempted > 0 and result.failed == 0
