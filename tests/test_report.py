"""The HTML report (geartrain report, gt.report): one self-contained page, written like
every writer, its sections where they apply; and, in headless Chromium where one is
installed, no JavaScript error and every figure drawn."""

import os
import re
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.cli import main
from geartrain.webreport.page import num

pytest.importorskip("plotly")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
#: The three reports the issue names: (name, train, input body)
REPORTS = (
    ("model_c", lambda: gt.models.model_c(), "driver"),
    ("planetary_3", lambda: gt.load(EXAMPLES / "planetary_3.toml"), "s1.sun"),
    ("two_stage_design", lambda: gt.load(EXAMPLES / "two_stage_design.toml"), "motor"),
)
MB = 1e6
#: A 3-D train's report (issue 26 on issue 27's trains): Friswell's rotor driven at s.n0
REPORTS_3D = (("friswell_rotor", lambda: gt.load(EXAMPLES / "friswell_rotor.toml"), "s.n0"),)


def sections(text: str) -> list[str]:
    return re.findall(r'<section id="([a-z_]+)"', text)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("reports")
    out = {}
    for name, make, body in REPORTS:
        out[name] = gt.report(make(), folder / f"{name}.html", input=body)
    for name, make, body in REPORTS_3D:
        out[name] = gt.report(make(), folder / f"{name}.html", input=body,
                              rpm=gt.Sweep(0, 6000, 41))  # fmt: skip
    return out


def test_a_3d_train_reports_what_applies_and_says_why_the_rest_is_left_out(written):
    text = written["friswell_rotor"].read_text(encoding="utf-8")
    assert written["friswell_rotor"].stat().st_size < 10 * MB
    # the Campbell diagram takes a 3-D train (camp3d); the run-up has nothing to excite
    # (no teeth, no shaft-order source) and nothing varies for a stability map
    assert sections(text) == ["model", "modes", "campbell", "frf", "warnings"]
    left = text[text.index("Sections left out") :]
    for name, why in (("run-up", "nothing to excite"), ("stability", "no element has")):
        row = re.search(rf"<td>{name}</td>\s*<td>([^<]*)</td>", left)
        assert row is not None and why in row.group(1), (name, left[:600])


def test_each_report_is_one_offline_page_under_10_mb(written):
    for name, path in written.items():
        text = path.read_text(encoding="utf-8")
        assert path.stat().st_size < 10 * MB, (name, path.stat().st_size)
        # nothing fetched at view time: no script, style or image from elsewhere
        assert not re.search(r'<script[^>]+src=|<link[^>]+href=|<img[^>]+src="http', text)
        # plotly's library once (its licence banner), a figure call per figure box
        assert text.count("plotly.js v") == 1, name
        assert text.count('class="gt-figure"') == text.count("Plotly.newPlot("), name


def test_sections_only_where_they_apply(written, tmp_path):
    assert sections(written["two_stage_design"].read_text()) == [
        "model",
        "modes",
        "campbell",
        "frf",
        "runup",
        "warnings",
    ]
    # Model C has no teeth: no run-up (and no varying stiffness: no stability map)
    assert sections(written["model_c"].read_text()) == [
        "model",
        "modes",
        "campbell",
        "frf",
        "warnings",
    ]
    # without an input body, nothing over speed, and the page says why
    bare = gt.report(gt.models.model_c(), tmp_path / "bare.html")
    text = bare.read_text()
    assert sections(text) == ["model", "modes", "frf", "warnings"]
    assert "no input body given" in text
    # a varying mesh stiffness: the stability map
    spv = gt.report(
        gt.load(EXAMPLES / "spur_pair_varying.toml"),
        tmp_path / "s.html",
        input="motor",
        rpm=gt.Sweep(0, 6000, 40),
    )
    assert "stability" in sections(spv.read_text())


def test_numbers_carry_their_units(written):
    text = written["model_c"].read_text()
    # Model C is in in-lbf-s: stiffnesses lbf/in, masses lbf s^2/in; frequencies in Hz
    assert "kx (lbf/in)" in text and "mass (lbf s^2/in)" in text
    assert "<th>unit</th>" in text
    two = written["two_stage_design"].read_text()
    # design data are stored in SI and shown in the train's system with their units
    assert "reference_diameter" in two and "derived geometry" in two


def test_the_planetary_sun_bearing_force_reports_no_peak(written):
    # in-phase planets load the sun in balance: its bearing force is rounding noise
    text = written["planetary_3"].read_text()
    row = re.search(r"<td>bearing forces</td><td>s1\.sun</td><td[^>]*>([^<]*)</td>.*?</tr>", text)
    assert row and row.group(1) == "0", row and row.group(0)
    assert "no peak: zero to within the numerical noise floor" in row.group(0)
    # while the meshes, which carry the excitation, peak
    mesh = re.search(r"<td>mesh forces</td><td>s1\.sun-p1</td><td[^>]*>([^<]*)</td>", text)
    assert float(mesh.group(1)) > 1e3


def test_refuses_to_overwrite_and_writes_atomically(tmp_path):
    target = tmp_path / "r.html"
    target.write_text("keep")
    with pytest.raises(gt.GearTrainError, match="exists"):
        gt.report(gt.models.model_a(), target)
    assert target.read_text() == "keep"
    gt.report(gt.models.model_a(), target, overwrite=True)
    assert target.read_text().startswith("<!DOCTYPE html>")
    assert [p.name for p in tmp_path.iterdir()] == ["r.html"]  # no temporary left


def test_the_command_line(tmp_path, capsys):
    out = tmp_path / "c.html"
    assert (
        main(["report", "model-c", "--out", str(out), "--input", "driver", "--rpm", "0:3000:31"])
        == 0
    )
    assert "wrote report" in capsys.readouterr().out and out.exists()
    assert main(["report", "model-c", "--out", str(out)]) == 2
    assert "exists" in capsys.readouterr().err
    assert main(["report", "model-c", "--out", str(tmp_path / "x.html"), "--input", "nope"]) == 2
    err = capsys.readouterr().err
    assert "unknown input body 'nope'" in err and not (tmp_path / "x.html").exists()


def test_a_section_is_one_registered_function(tmp_path):
    from geartrain.webreport import sections as registry

    @gt.webreport.section("extra", "An added analysis", 55)
    def extra(ctx):
        return f"<p>{len(ctx.train.bodies)} bodies</p>"

    try:
        text = gt.report(gt.models.model_a(), tmp_path / "a.html").read_text()
    finally:
        registry.SECTIONS.pop("extra")
    assert sections(text)[-2:] == ["extra", "warnings"]
    assert "<p>4 bodies</p>" in text


# ------------------------------------------------------------------ in a real browser
def _browser():
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    import browser as b

    return b


@pytest.mark.slow
@pytest.mark.parametrize("name", [r[0] for r in REPORTS + REPORTS_3D])
def test_the_report_renders_in_headless_chromium(name, written, tmp_path):
    _renders(written[name], name, tmp_path)


def _renders(page, name, tmp_path):
    b = _browser()
    if b.chromium() is None:
        pytest.skip("no chromium on the PATH (.ci/run installs Debian's chromium)")
    seen = b.open_page(page, tmp_path)
    assert seen["errors"] == [] and seen["console"] == [], seen
    assert seen["figures"] and len(seen["figures"]) == seen["divs"]
    for fig in seen["figures"]:
        # every figure drew its data (SVG paths with a shape), titled its axes with units
        assert fig["traces"] > 0 and fig["paths"] > 0, fig
        assert fig["legend"] > 0, fig
        assert "(" in fig["xtitle"] and "(" in fig["ytitle"], fig
    shots = Path(os.environ.get("GEARTRAIN_SCREENSHOTS", tmp_path))
    shots.mkdir(parents=True, exist_ok=True)
    png = b.screenshot(page, shots / f"report_{name}.png", min(seen["height"], 16000))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _te_and_noise_pages(tmp_path):
    t = gt.load(EXAMPLES / "spur_pair_contact.toml")
    t.set("pinion-wheel", "ste", {"model": "contact", "torque": "200 N m"})
    from test_noise import _file, _paths

    train = gt.load("examples/model_c_teeth.toml")
    flat = np.full(400, 1e-3 + 0j)  # Pa/N on test_noise's frequency grid
    tf = _file(tmp_path, _paths(train.names_of("bearing"), ["mic"], lambda b, c, r: flat))
    rpm = gt.Sweep(1000, 6000, 11)
    return t, train, tf, rpm


@pytest.mark.slow
def test_the_transmission_error_and_sound_sections_render_in_headless_chromium(tmp_path):
    t, train, tf, rpm = _te_and_noise_pages(tmp_path)
    te = gt.report(t, tmp_path / "te.html", input="motor", rpm=rpm)
    assert "te" in sections(te.read_text())
    _renders(te, "spur_pair_contact_te", tmp_path)
    sound = gt.report(train, tmp_path / "n.html", input="driver", rpm=rpm, transfers=tf)
    assert "noise" in sections(sound.read_text())
    _renders(sound, "model_c_teeth_noise", tmp_path)


def test_transmission_error_and_sound_sections_where_their_inputs_are(tmp_path):
    # a mesh whose STE is computed from its teeth: the loaded-STE section, its numbers
    # those of gt.contact at the token's torque (a second run, compared in the page)
    t = gt.load(EXAMPLES / "spur_pair_contact.toml")
    t.set("pinion-wheel", "ste", {"model": "contact", "torque": "200 N m"})
    te = gt.contact(t, "pinion-wheel", "200 N m")
    page = gt.report(t, tmp_path / "te.html").read_text()
    assert "te" in sections(page)
    assert num(te.peak_to_peak) in page
    # without such a mesh, or without a transfer file, each is left out with the reason
    plain = gt.report(gt.load(EXAMPLES / "spur_pair_contact.toml"), tmp_path / "p.html")
    text = plain.read_text()
    assert "te" not in sections(text) and "noise" not in sections(text)
    assert "computed from its teeth" in text and "no transfer file given" in text
    # a transfer file: the sound levels per order at each receiver
    _, train, tf, rpm = _te_and_noise_pages(tmp_path)
    levels = gt.noise(train, tf, input="driver", rpm=rpm)
    page = gt.report(train, tmp_path / "n.html", input="driver", rpm=rpm, transfers=tf)
    text = page.read_text()
    assert "noise" in sections(text)
    top = levels.peaks["mic"][0]["level_db"]
    assert f"{top:.4g}" in text
    # a transfer file already read gives the same page's levels
    from geartrain.quantities.transfer_files import read_transfers

    again = gt.report(train, tmp_path / "n2.html", input="driver", rpm=rpm,
                      transfers=read_transfers(tf))  # fmt: skip
    assert f"{top:.4g}" in again.read_text()
    with pytest.raises(gt.GearTrainError, match="transfers"):
        gt.report(train, tmp_path / "x.html", input="driver", transfers=tmp_path / "none.csv")
