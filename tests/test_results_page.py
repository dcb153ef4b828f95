"""benchmarks/RESULTS.md and the README's results table are what tools/results_page.py makes of
benchmarks/results/*.json: rerun a benchmark, then `make results`. No torch, well under a second."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def rp():
    spec = importlib.util.spec_from_file_location("results_page", ROOT / "tools" / "results_page.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_committed_results_page_is_the_regenerated_one(rp):
    text = rp.page()
    assert rp.PAGE.read_text() == text, "benchmarks/RESULTS.md is stale: run `make results`"
    assert len(text.encode()) <= 16 * 1024  # 15 KiB until the studio's load line


def test_the_readmes_results_table_is_the_regenerated_one(rp):
    readme = rp.README.read_text()
    assert rp.with_readme_table(readme, rp.readme_table()) == readme, "README.md's results table is stale: " \
        "run `make results`"
    assert readme.count(rp.BEGIN) == 1 and readme.count(rp.END) == 1


def test_every_result_file_is_on_the_page_with_its_command(rp):
    """No stale rerun variants in benchmarks/results/: each JSON there is read by the page, and each file the page
    names a command for exists."""
    rp.READ.clear()
    rp.page()
    on_disk = {p.name for p in rp.RESULTS.glob("*.json")}
    assert on_disk == rp.READ
    assert set(rp.SOURCES) <= on_disk
    for name in rp.READ:  # the JSON parses and is not empty
        assert json.loads((rp.RESULTS / name).read_text())


def test_the_page_reads_its_numbers_from_the_json(rp, tmp_path, monkeypatch):
    """A changed result changes the page and the README's table (nothing typed by hand)."""
    b = json.loads((rp.RESULTS / "bandai-heldout.json").read_text())
    b["style_controls"]["methods"]["rsmt"]["transfer"]["asked"] = 0.123456
    for p in rp.RESULTS.glob("*"):
        (tmp_path / p.name).write_bytes(p.read_bytes())
    (tmp_path / "bandai-heldout.json").write_text(json.dumps(b))
    monkeypatch.setattr(rp, "RESULTS", tmp_path)
    assert "**12.3%**" in rp.readme_table()
    assert "| rsmt | 12.3% / " in rp.page()


def test_a_readme_without_the_markers_is_a_one_line_error(rp):
    with pytest.raises(SystemExit, match="markers"):
        rp.with_readme_table("# no markers\n", "| a |\n")


def test_the_benchmarks_readme_describes_the_scripts_and_types_no_result():
    """benchmarks/README.md: under 15 KB, every maintained script in it, no result typed by hand (shares, ratios,
    times: those are on the generated page)."""
    import re

    text = (ROOT / "benchmarks" / "README.md").read_text()
    assert len(text.encode()) <= 15 * 1024
    for script in (ROOT / "benchmarks").glob("*.py"):
        assert f"`{script.name}`" in text, script.name
    assert not re.findall(r"\d(?:\.\d+)?\s?(?:%|×|ms\b|cm/frame)", text)
