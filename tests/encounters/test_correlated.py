"""The correlated-model builder against the 50 encounters Lincoln Laboratory's own simulator
made (tests/encounters/ll-reference): from their initial rows and per-second commands it
reproduces their tracks (positions within 350 ft over the 50 s, altitudes within 5 ft), and
the geometry at TCA is exactly the sampled one."""

from pathlib import Path

import numpy as np
import pytest

from harness.encounters.correlated import TCA_S, Schedule, build

REF = Path(__file__).resolve().parent / "ll-reference"
FT, KT, NM = 0.3048, 1852.0 / 3600.0, 1852.0


def _table(name: str) -> list[list[str]]:
    lines = (REF / name).read_text(encoding="ascii").replace("\r", "").splitlines()
    return [ln.split("\t") for ln in lines if ln.strip()]


ENCOUNTERS = {int(r[0]): r for r in _table("cor_enc.txt")}
AC = {k: {} for k in (1, 2)}
for k, name in ((1, "cor_ac1.txt"), (2, "cor_ac2.txt")):
    for r in _table(name):
        AC[k].setdefault(int(r[0]), []).append([float(x) for x in r[1:]])


def schedule(rows: np.ndarray) -> Schedule:
    # rows: t, ḣ [ft/min], ψ̇ [deg/s], v̇ [kt/s], v [kt], x, y, h [ft], ψ [deg]
    return Schedule(
        speed0_mps=rows[0, 4] * KT,
        accel_mps2=rows[0, 3] * KT,
        vertical_rate_mps=rows[:50, 1] * FT / 60.0,
        turn_rate_radps=np.radians(rows[:50, 2]),
    )


@pytest.mark.parametrize("eid", sorted(ENCOUNTERS))
def test_the_builder_reproduces_lincoln_laboratorys_encounter(eid: int) -> None:
    enc = ENCOUNTERS[eid]
    chi, beta, hmd_nm, vmd_ft, h_ft = int(enc[3]), float(enc[4]), float(enc[15]), float(
        enc[16]), float(enc[17])  # fmt: skip
    r1, r2 = np.array(AC[1][eid]), np.array(AC[2][eid])
    built = build(
        schedule(r1), schedule(r2), beta_rad=np.radians(beta), hmd_m=hmd_nm * NM,
        vmd_m=vmd_ft * FT, ahead=chi == 1, own_altitude_at_tca_m=h_ft * FT,
    )  # fmt: skip
    for track, ref in ((built.own, r1), (built.intruder, r2)):
        horizontal = np.hypot(
            track.pos_m[:, 0] - ref[:, 5] * FT, track.pos_m[:, 1] - ref[:, 6] * FT
        )
        assert horizontal.max() <= 350 * FT, (eid, horizontal.max() / FT)
        assert np.abs(track.pos_m[:, 2] - ref[:, 7] * FT).max() <= 5 * FT
    # The geometry at TCA, exactly.
    p1, p2 = built.own.pos_m[TCA_S], built.intruder.pos_m[TCA_S]
    assert np.allclose(p1[:2], 0.0, atol=1e-9) and abs(built.own.heading_rad[TCA_S]) < 1e-12
    assert np.hypot(*(p2[:2] - p1[:2])) == pytest.approx(hmd_nm * NM, rel=1e-12)
    assert p1[2] - p2[2] == pytest.approx(vmd_ft * FT, abs=1e-9)
    assert built.intruder.heading_rad[TCA_S] == pytest.approx(np.radians(beta), abs=1e-12)
    assert (p2[0] > 0.0) == (chi == 1)  # ahead of aircraft 1 (χ = 1) or behind


def test_sampled_encounters_have_their_geometry_at_tca() -> None:
    from harness.encounters import CORRELATED
    from harness.encounters.correlated import LAYERS_FT, from_samples
    from harness.encounters.model_file import read_model
    from harness.encounters.sampler import sample

    s = sample(read_model(CORRELATED), 300, np.random.default_rng(8))
    built = from_samples(s, np.random.default_rng(9))
    for k, e in enumerate(built):
        p1, p2 = e.own.pos_m[TCA_S], e.intruder.pos_m[TCA_S]
        assert np.hypot(*(p2[:2] - p1[:2])) == pytest.approx(s.column("hmd")[k] * NM, rel=1e-9)
        assert p1[2] - p2[2] == pytest.approx(s.column("vmd")[k] * FT, abs=1e-6)
        relative = (e.intruder.heading_rad[TCA_S] - e.own.heading_rad[TCA_S]) % (2 * np.pi)
        assert relative == pytest.approx(np.radians(s.column("\\beta")[k]) % (2 * np.pi), abs=1e-9)
        assert (p2[0] > 0.0) == (s.column("\\chi")[k] == 1) or abs(p2[0]) < 1e-6
        lo, hi = LAYERS_FT[int(s.column("L")[k]) - 1]
        assert lo * FT <= p2[2] <= hi * FT  # the lower aircraft in its layer at TCA


def test_the_page_quotes_the_builders_constants() -> None:
    from harness.encounters.correlated import LAYERS_FT, SUBSTEPS, TCA_S

    page = (Path(__file__).resolve().parents[2] / "docs" / "encounter-models.md").read_text()
    assert f"in {SUBSTEPS} midpoint steps a second" in page and f"{TCA_S} s into" in page
    assert "29 000–50 000 ft" in page and LAYERS_FT[-1] == (29000.0, 50000.0)
