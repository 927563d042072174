"""Fixtures shared by the unit tests."""

from __future__ import annotations

import pytest

from validation import known_disagreements


@pytest.fixture
def document_disagreement(monkeypatch):
    """Register a test double's check id as a documented disagreement (validation.known_disagreements), as the real
    ones are: without an entry a tagged failure counts as a failure. Call it with the id and, optionally, the
    heading text; the entry is removed after the test."""
    def register(check_id: str, heading: str = "a test double's entry") -> None:
        monkeypatch.setitem(known_disagreements.DOCUMENTED, check_id, ("docs/report.md", heading))

    return register
