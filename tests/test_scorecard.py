"""The scorecard records only checks that passed, and reads them back."""
import json

import pytest

from drag_series import scorecard


def test_claim_round_trip(tmp_path, capsys):
    assert scorecard.claim("eq:Phiterms", "reproduced", "symbolic", "a0..a4 as printed", checked=True) is None
    line = capsys.readouterr().out.strip()
    assert line == "CLAIM [eq:Phiterms] reproduced (symbolic): a0..a4 as printed"
    nb = {"cells": [{"cell_type": "code", "outputs": [
        {"output_type": "stream", "name": "stdout", "text": ["other\n", line + "\n"]}]}]}
    (tmp_path / "chap.ipynb").write_text(json.dumps(nb))
    rows = scorecard.collect(tmp_path)
    assert rows == [scorecard.Claim("eq:Phiterms", "reproduced", "symbolic", "a0..a4 as printed", "chap")]


def test_failed_check_cannot_be_recorded():
    with pytest.raises(AssertionError, match="failed"):
        scorecard.claim("eq:x", "reproduced", "numerical", "anything", checked=False)


@pytest.mark.parametrize("kw, match", [
    (dict(verdict="fine"), "verdict must be one of"),
    (dict(how="guess"), "how must be one of"),
    (dict(text="two\nlines"), "one line"),
])
def test_bad_claims(kw, match):
    args = dict(label="eq:x", verdict="reproduced", how="numerical", text="t", checked=True)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        scorecard.claim(**args)


def test_bound_gives_the_decade():
    assert scorecard.bound(2.3e-13) == "<= 1e-12"
    assert scorecard.bound([1e-14, -3e-12]) == "<= 1e-11"
    assert scorecard.bound(1e-12) == "<= 1e-12"
    assert scorecard.bound(0.0) == "= 0"
    with pytest.raises(ValueError, match="finite"):
        scorecard.bound(float("nan"))
