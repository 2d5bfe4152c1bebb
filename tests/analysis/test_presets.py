"""The examples' presets: their variables (knobs and step caps scaled to last as long in
time), the choice of "fast" from the study's rows, and the committed files being what the
records give."""
import json
import math
import os

import pytest

from cohesive_disk.reproduction import cases, presets, tradeoff
from cohesive_disk.reproduction.folders import DOCS

from tradeoff_records import rec, study


def parse(text):
    return {line.split()[1]: line.split()[3] for line in text.splitlines()
            if line.startswith("variable ")}


def test_reference_variables_scale_the_step_caps_with_the_time_step():
    v = presets.preset_variables(cases.TRADE_REFERENCE)
    assert v["kappa"] == "100000" and v["dt_divisor"] == "100" and v["eq_tolerance"] == "1e-05"
    # dt is sqrt(10) x 2 smaller than at kappa = 1e4, tau/50
    assert int(v["max_steps"]) == round(3000000 * 2 * math.sqrt(10))
    assert int(v["settle_steps"]) == round(200000 * 2 * math.sqrt(10))
    paper = presets.preset_variables(presets.PAPER)
    assert paper["eq_tolerance"] == "0" and paper["dt_divisor"] == "50"
    assert int(paper["max_steps"]) == round(3000000 * math.sqrt(10))


@pytest.mark.parametrize("knob, value", [("mass_scale", 0.1), ("erate", 0.05)])
def test_protocol_knobs_make_no_preset(knob, value):
    with pytest.raises(ValueError, match=knob):
        presets.preset_variables(dict(cases.TRADE_REFERENCE, **{knob: value}))


def test_fast_is_the_cheapest_numerical_setting_within_in_every_case():
    rs = study()      # dt_divisor50: within, 2x; kappa10000: 4 sd off; n400: not numerical
    rs += [rec("tolerance0.001", s, p, 80.0) for s, p in ((1, 0.70), (2, 0.72), (3, 0.71))]
    label, settings, speedup = presets.fast_setting(tradeoff.comparison(rs))
    assert label == "dt_divisor50" and settings["dt_divisor"] == 50
    assert speedup == pytest.approx(2.0)
    # a second case whose reference exists but dt_divisor50 was not run there: not chosen
    rs2 = rs + [rec("reference", s, p, 100.0, phi_I=0.36) for s, p in ((1, 0.6), (2, 0.62))]
    rs2 += [rec("tolerance0.001", s, p, 90.0, phi_I=0.36) for s, p in ((1, 0.6), (2, 0.62))]
    label, _, speedup = presets.fast_setting(tradeoff.comparison(rs2))
    assert label == "tolerance0.001" and speedup == pytest.approx(100 / 90)
    # nothing within: no fast setting, and the fast file is the reference
    far = [r for r in rs if not r["case"].startswith(("trade_m1_phi0.13_dt", "trade_m1_phi0.13_tol"))]
    assert presets.fast_setting(tradeoff.comparison(far)) is None


def test_written_presets(tmp_path):
    assert presets.write_presets(tradeoff.comparison(study()), tmp_path) == ("dt_divisor50", 2.0)
    fast = parse((tmp_path / "fast.lmp").read_text())
    assert fast["dt_divisor"] == "50" and fast["kappa"] == "100000"
    assert parse((tmp_path / "converged.lmp").read_text()) == presets.preset_variables(
        cases.TRADE_REFERENCE)
    assert "paper" in (tmp_path / "paper.lmp").read_text()


def test_committed_presets_are_what_the_records_give(tmp_path):
    with open(os.path.join(DOCS, "results.json")) as f:
        records = json.load(f)
    presets.write_presets(tradeoff.comparison(records), tmp_path)
    for name in ("fast", "paper", "converged"):
        with open(os.path.join(presets.FOLDER, f"{name}.lmp")) as f:
            assert f.read() == (tmp_path / f"{name}.lmp").read_text(), (
                f"examples/common/presets/{name}.lmp is stale: run driver.py tradeoff")
