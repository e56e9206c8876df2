"""Paths the tests share: the source tree's configs and the command-line program."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("DWMPC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CONFIGS = SOURCE / "configs"


@pytest.fixture
def configs():
    return CONFIGS


@pytest.fixture
def cli():
    path = os.environ.get("DWMPC_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("DWMPC_CLI must name the built dwmpc program (ctest sets it)")
    return path
