"""Shared pytest fixtures: paths to ../shared (skipped when absent) and tmp dirs."""

import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"


def shared_path(relative: str) -> pathlib.Path:
    """Path below ../shared, or skip the test with a message when it is absent."""
    p = SHARED / relative
    if not p.exists():
        pytest.skip(f"../shared/{relative} is absent; skip")
    return p


@pytest.fixture
def shared():
    return shared_path
