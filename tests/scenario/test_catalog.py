"""The shipped scenarios as `harness scenarios` lists them: each with the first sentence of its
description, never cut after an abbreviation."""

from harness.catalog import (
    _ABBREVIATIONS,
    _first_sentence,
    _parsed_description,
    _sentence,
    shipped_files,
    shipped_scenarios,
)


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


def test_shipped_campaigns_settings_and_encounters_are_found_by_name(capsys) -> None:
    import pytest

    from harness.catalog import find_campaign, shipped_files
    from harness.cli import main
    from harness.errors import HarnessError

    files = shipped_files()
    assert {f.kind for f in files} == {"campaign", "settings", "daa"}
    for f in files:
        assert f.description and not f.description.endswith(_ABBREVIATIONS), f.path
    assert find_campaign("ch4_geometry_ci").name == "ch4_geometry_ci.yaml"
    assert find_campaign("campaigns/methods_ci.yaml").name == "methods_ci.yaml"
    with pytest.raises(HarnessError, match="did you mean methods_ci"):
        find_campaign("method_ci")
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    assert "shipped campaigns" in out and "small_uav_ci" in out
    assert "crosswind_ch4.set" in out and "H1_SUM.daa" in out


def test_a_description_read_as_text_is_what_yaml_parses() -> None:
    """The listing reads block-scalar descriptions as text (no YAML parse): for every shipped
    scenario and campaign that text is the YAML parser's."""
    files = [s.path for s in shipped_scenarios()]
    files += [f.path for f in shipped_files() if f.kind == "campaign"]
    assert len(files) > 30
    for path in files:
        lines = path.read_text(encoding="utf-8").splitlines()
        start = next(i for i, x in enumerate(lines) if x.startswith("description:"))
        end = start + 1
        while end < len(lines) and (not lines[end].strip() or lines[end][0] in " \t#"):
            end += 1
        parsed = _parsed_description("\n".join(lines[start:end]))
        assert parsed, path
        assert _first_sentence(path) == _sentence(parsed), path


def test_a_description_in_another_form_is_parsed(tmp_path) -> None:
    path = tmp_path / "x.yaml"
    path.write_text('seed: 1\ndescription: "Quoted: a head-on. Then more."\nduration_s: 1\n')
    assert _first_sentence(path) == "Quoted: a head-on."
