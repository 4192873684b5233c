"""The MCAP log: readable by stock readers, documented channels, deterministic, always finished."""

import json
from pathlib import Path

import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory

from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.run.summary import StopReason
from harness.scenario import load_scenario_text


def run(text: str, path: Path, progress=None):
    return run_scenario(load_scenario_text(text), text, path, progress)


def messages(path: Path, topic_prefix: str = "") -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (ch.topic, m.log_time, m.data)
            for _s, ch, m in make_reader(f).iter_messages(log_time_order=True)
            if ch.topic.startswith(topic_prefix)
        ]


def test_log_has_the_documented_channels_and_metadata(short_head_on, tmp_path: Path) -> None:
    text = short_head_on(duration=10)
    result = run(text, tmp_path / "run.mcap")
    assert result.log_path == tmp_path / "run.mcap"
    assert not list(tmp_path.glob("*.part"))
    with open(result.log_path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        topics = {c.topic: c for c in summary.channels.values()}
        schemas = summary.schemas
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
    for aid in ("own", "intr"):
        assert topics[f"/aircraft/{aid}/state"].message_encoding == "json"
        assert schemas[topics[f"/aircraft/{aid}/state"].schema_id].encoding == "jsonschema"
        assert schemas[topics[f"/aircraft/{aid}/location"].schema_id].name == "foxglove.LocationFix"
    assert schemas[topics["/tf"].schema_id].name == "foxglove.FrameTransforms"
    assert schemas[topics["/scene"].schema_id].name == "foxglove.SceneUpdate"
    assert {"/summary", "/events"} <= set(topics)
    assert meta["scenario"]["text"] == text
    assert meta["scenario"]["seed"] == "7"
    assert meta["scenario"]["jsbsim_version"]
    # 20 Hz state for 10 s, both ends included.
    states = [m for m in messages(result.log_path, "/aircraft/own/state")]
    assert len(states) == 201
    first = json.loads(states[0][2])
    for field in (
        "t_s",
        "pos_enu_m",
        "vel_enu_mps",
        "lat_deg",
        "lon_deg",
        "alt_msl_m",
        "roll_rad",
        "pitch_rad",
        "heading_rad",
        "rates_radps",
        "airspeed_mps",
        "alpha_rad",
        "beta_rad",
    ):
        assert field in first
    assert first["pos_enu_m"] == pytest.approx([0.0, -3000.0, 3000.0], abs=1.0)
    controls = json.loads(messages(result.log_path, "/aircraft/own/controls")[5][2])
    assert {"aileron_rad", "elevator_rad", "rudder_rad", "throttle_norm"} <= set(controls)
    assert len(controls["throttle_norm"]) == 2


def test_foxglove_messages_decode_with_a_stock_protobuf_decoder(
    short_head_on, tmp_path: Path
) -> None:
    result = run(short_head_on(duration=3), tmp_path / "run.mcap")
    with open(result.log_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[ProtobufDecoderFactory()])
        fixes = [
            m for _s, c, _m, m in reader.iter_decoded_messages(topics=["/aircraft/own/location"])
        ]
    with open(result.log_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[ProtobufDecoderFactory()])
        tfs = [m for _s, c, _m, m in reader.iter_decoded_messages(topics=["/tf"])]
    assert fixes[0].latitude == pytest.approx(45.5 - 3000 / 111_000, abs=0.01)
    assert fixes[0].altitude == pytest.approx(3000.0, abs=1.0)
    assert {t.child_frame_id for t in tfs[0].transforms} == {"own", "intr"}
    own = next(t for t in tfs[0].transforms if t.child_frame_id == "own")
    assert own.parent_frame_id == "enu"
    assert own.translation.y == pytest.approx(-3000.0, abs=1.0)
    # Flying north: the body x axis (forward) is ENU north, so yaw is +90° about up.
    assert own.rotation.z == pytest.approx(2**-0.5, abs=0.02)
    with open(result.log_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[ProtobufDecoderFactory()])
        (scene,) = [m for _s, _c, _m, m in reader.iter_decoded_messages(topics=["/scene"])]
    entity = {e.id: e for e in scene.entities}["intr"]
    assert entity.frame_id == "intr" and entity.frame_locked
    assert entity.spheres[0].size.x == pytest.approx(1852.0)  # D_safe/2 radius


def test_same_seed_gives_identical_message_data(short_head_on, tmp_path: Path) -> None:
    text = short_head_on(duration=15)
    a = run(text, tmp_path / "a.mcap")
    b = run(text, tmp_path / "b.mcap")
    ma, mb = messages(a.log_path), messages(b.log_path)
    assert len(ma) == len(mb) > 0
    assert ma == mb


def test_interrupted_run_still_leaves_a_finished_log(short_head_on, tmp_path: Path) -> None:
    def interrupt(t: float) -> None:
        if t >= 5.0:
            raise KeyboardInterrupt

    result = run(short_head_on(duration=30), tmp_path / "run.mcap", interrupt)
    log = read_log(result.log_path)
    assert log.summary is not None
    assert log.summary.stop_reason is StopReason.INTERRUPTED
    assert 4.9 < log.summary.t_end_s < 6.0
    assert "interrupted" in log.summary.stop_detail


def test_crash_inside_the_loop_is_recorded(short_head_on, tmp_path: Path) -> None:
    def crash(t: float) -> None:
        if t >= 2.0:
            raise RuntimeError("sensor exploded")

    result = run(short_head_on(duration=30), tmp_path / "run.mcap", crash)
    assert isinstance(result.error, RuntimeError)
    log = read_log(result.log_path)
    assert log.summary is not None and log.summary.stop_reason is StopReason.ERROR
    assert "sensor exploded" in log.summary.stop_detail


def test_flying_into_the_ground_stops_the_run_with_the_reason(tmp_path: Path) -> None:
    text = """\
schema_version: 1
name: cfit
duration_s: 200
origin: {lat_deg: 45.5, lon_deg: -73.6}
aircraft:
  - id: c172
    role: ownship
    model: c172p
    initial: {position: {enu_m: [0, 0, 150]}, heading_deg: 0, airspeed_mps: 55}
    pilot:
      commands: [{at_s: 1, altitude_m: -200, climb_rate_mps: 5}]
"""
    result = run(text, tmp_path / "cfit.mcap")
    log = read_log(result.log_path)
    assert log.summary is not None
    assert log.summary.stop_reason is StopReason.GROUND_CONTACT
    assert 20.0 < log.summary.t_end_s < 60.0
    assert "c172" in log.summary.stop_detail
