"""The stored notebooks are deterministic: no execution timestamps in their
metadata (nbval compares outputs, not metadata, so only this test sees them)."""

import json
from pathlib import Path

import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 12


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_execution_timestamps(path):
    nb = json.loads(path.read_text())
    stamped = [i for i, cell in enumerate(nb["cells"]) if "execution" in cell.get("metadata", {})]
    assert not stamped, (f"{path.name}: cells {stamped} carry execution timestamps; re-execute "
                         f"with --ExecutePreprocessor.record_timing=False (README)")
