"""The shipped scenarios as `harness scenarios` lists them: each with the first sentence of its
description, never cut after an abbreviation."""

from harness.catalog import _ABBREVIATIONS, shipped_scenarios


def test_every_shipped_scenario_has_a_whole_first_sentence() -> None:
    shipped = shipped_scenarios()
    assert len(shipped) >= 25
    for s in shipped:
        assert s.description, s.path
        assert not s.description.endswith(_ABBREVIATIONS), (s.name, s.description)
        assert s.description[0].isupper(), (s.name, s.description)


def test_a_sentence_runs_past_figure_and_equation_numbers(tmp_path) -> None:
    from harness.catalog import _first_sentence

    f = tmp_path / "x.yaml"
    f.write_text(
        "schema_version: 1\nname: x\ndescription: >\n  Flies Fig. 4.3, e.g. the head-on of\n"
        "  eq. 12. Then more.\n\n  Still the description.\naircraft: []\n",
        encoding="utf-8",
    )
    assert _first_sentence(f) == "Flies Fig. 4.3, e.g. the head-on of eq. 12."
