"""The MCAP log: readable by stock readers, holds the run's states, deterministic, finished."""

import json
import math
from pathlib import Path

import jsbsim
import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory
from scipy.spatial.transform import Rotation

from harness.record.channels import LOG_EPOCH_NS
from harness.replay.reader import read_log
from harness.run.runner import run_scenario
from harness.run.summary import StopReason
from harness.scenario import load_scenario_text

STATE_FIELDS = (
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
    "wind_enu_mps",
    "density_kgm3",
)


def run(text: str, path: Path, progress=None):
    return run_scenario(load_scenario_text(text), text, path, progress)


def messages(path: Path, topic_prefix: str = "") -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (ch.topic, m.log_time, m.data)
            for _s, ch, m in make_reader(f).iter_messages(log_time_order=True)
            if ch.topic.startswith(topic_prefix)
        ]


def decoded(path: Path, topic: str) -> list:
    """Protobuf messages of a topic, decoded by the stock mcap-protobuf decoder."""
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[ProtobufDecoderFactory()])
        return [m for _s, _c, _m, m in reader.iter_decoded_messages(topics=[topic])]


def by_stamp(states: dict) -> dict[int, object]:
    """States by their log timestamp: the log's epoch plus the simulation time [ns]."""
    return {LOG_EPOCH_NS + round(t * 1e9): s for t, s in states.items()}


def stamp_ns(msg) -> int:
    return msg.timestamp.seconds * 1_000_000_000 + msg.timestamp.nanos


def test_log_has_the_documented_channels_and_metadata(head_on_flight) -> None:
    path = head_on_flight.result.log_path
    assert path is not None and path.is_file() and not list(path.parent.glob("*.part"))
    with open(path, "rb") as f:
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
    assert meta["scenario"]["text"] == head_on_flight.text
    assert meta["scenario"]["seed"] == str(head_on_flight.scenario.seed)
    assert meta["scenario"]["jsbsim_version"] == jsbsim.__version__


def test_logged_states_and_controls_are_the_states_the_run_read(head_on_flight) -> None:
    scenario = head_on_flight.scenario
    path = head_on_flight.result.log_path
    n_log = round(scenario.duration_s * scenario.rates.log_hz) + 1  # both ends included
    for spec in scenario.aircraft:
        produced = head_on_flight.states[spec.id]
        logged = [json.loads(d) for _t, _l, d in messages(path, f"/aircraft/{spec.id}/state")]
        assert len(logged) == n_log
        assert logged[0]["pos_enu_m"] == pytest.approx(spec.initial.position.enu_m, abs=1.0)
        for msg in logged:
            s = produced[msg["t_s"]]
            for field in STATE_FIELDS:
                assert msg[field] == pytest.approx(np.asarray(getattr(s, field)), abs=0), field
        controls = [json.loads(d) for _t, _l, d in messages(path, f"/aircraft/{spec.id}/controls")]
        assert len(controls) == n_log
        for msg in controls:
            c = produced[msg["t_s"]].controls
            assert (msg["aileron_rad"], msg["elevator_rad"], msg["rudder_rad"]) == (
                c.aileron_rad,
                c.elevator_rad,
                c.rudder_rad,
            )
            assert msg["throttle_norm"] == list(c.throttle_norm) and len(c.throttle_norm) == 2


def test_logged_summary_is_the_runs_and_its_closest_approach_is_in_the_logged_states(
    head_on_flight,
) -> None:
    path = head_on_flight.result.log_path
    ((_t, _l, data),) = messages(path, "/summary")
    logged = json.loads(data)
    assert logged == json.loads(json.dumps(head_on_flight.result.summary.to_json()))
    own, intr = (
        {m["t_s"]: np.array(m["pos_enu_m"]) for m in map(json.loads, (d for *_, d in
         messages(path, f"/aircraft/{aid}/state")))}
        for aid in ("own", "intr")
    )  # fmt: skip
    d_log = min(float(np.linalg.norm(own[t] - intr[t])) for t in own)
    (pair,) = logged["pairs"]
    # the monitor samples at the pilot rate, the log at its own: both 20 Hz here
    assert d_log == pytest.approx(pair["min_3d_m"], abs=1e-3)
    # Head on at 2 × 150 m/s from 6 km apart with a 200 m offset: still closing at 10 s.
    t_end = max(own)
    assert d_log == pytest.approx(float(np.linalg.norm(own[t_end] - intr[t_end])))
    assert d_log == pytest.approx(math.hypot(200.0, 6000.0 - 300.0 * t_end), abs=20.0)


def test_foxglove_messages_decode_with_a_stock_protobuf_decoder(head_on_flight) -> None:
    path = head_on_flight.result.log_path
    produced = {aid: by_stamp(states) for aid, states in head_on_flight.states.items()}
    fixes = decoded(path, "/aircraft/own/location")
    assert len(fixes) == len(messages(path, "/aircraft/own/state"))
    for fix in fixes:
        s = produced["own"][stamp_ns(fix)]
        assert (fix.latitude, fix.longitude, fix.altitude) == pytest.approx(
            (s.lat_deg, s.lon_deg, s.alt_msl_m), abs=1e-12
        )
    tfs = decoded(path, "/tf")
    assert len(tfs) == len(fixes)
    for tf in tfs[::10]:
        assert {t.child_frame_id for t in tf.transforms} == {"own", "intr"}
        for t in tf.transforms:
            s = produced[t.child_frame_id][stamp_ns(t)]
            assert t.parent_frame_id == "enu"
            translation = [t.translation.x, t.translation.y, t.translation.z]
            assert translation == pytest.approx(list(s.pos_enu_m), abs=1e-9)
            q = t.rotation
            rot = Rotation.from_quat([q.x, q.y, q.z, q.w])
            # The frame is x forward, y left, z up: its x axis is the nose, its y axis the
            # left wing, in ENU from the heading ψ (from north), pitch θ and roll φ.
            psi, theta, phi = s.heading_rad, s.pitch_rad, s.roll_rad
            nose = [
                math.sin(psi) * math.cos(theta),
                math.cos(psi) * math.cos(theta),
                math.sin(theta),
            ]
            assert rot.apply([1.0, 0.0, 0.0]) == pytest.approx(nose, abs=1e-9)
            up_body = rot.apply([0.0, 0.0, 1.0])
            right = [math.cos(psi), -math.sin(psi), 0.0]  # the right wing when level
            assert float(np.dot(up_body, right)) == pytest.approx(math.sin(phi), abs=1e-9)
    (scene,) = decoded(path, "/scene")
    entity = {e.id: e for e in scene.entities}["intr"]
    assert entity.frame_id == "intr" and entity.frame_locked
    # a sphere of radius D_safe/2 about each aircraft: they touch at D_safe
    assert entity.spheres[0].size.x == pytest.approx(head_on_flight.scenario.detect.d_safe_m)


def test_same_seed_gives_identical_message_data(head_on_flight, tmp_path: Path) -> None:
    again = run(head_on_flight.text, tmp_path / "again.mcap")
    ma, mb = messages(head_on_flight.result.log_path), messages(again.log_path)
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


_SENSED_INTRUDER = """\
  - id: other
    role: intruder
    model: c172p
    initial: {position: {enu_m: [3000, 3000, 600]}, heading_deg: 180, airspeed_mps: 55}
link: {}
"""


@pytest.mark.parametrize("sensed", [False, True], ids=["alone", "with the link"])
def test_flying_into_the_ground_stops_the_run_with_the_reason(tmp_path: Path, sensed: bool) -> None:
    """Ground contact ends the run; with the sensing link on, the contact is found at a
    sense tick's step (both ticks run at 10 Hz multiples) and no sense tick runs on it."""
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
""" + (_SENSED_INTRUDER if sensed else "")
    result = run(text, tmp_path / "cfit.mcap")
    log = read_log(result.log_path)
    assert log.summary is not None
    assert log.summary.stop_reason is StopReason.GROUND_CONTACT
    assert 20.0 < log.summary.t_end_s < 60.0
    assert "c172" in log.summary.stop_detail
    if sensed:
        sensed_t = [m["t_s"] for m in log.topics["/sa/detections"]]
        tenths = log.summary.t_end_s * 10.0
        assert abs(tenths - round(tenths)) < 1e-6  # a sense tick's step
        assert 0.0 < log.summary.t_end_s - max(sensed_t) < 0.1 + 1e-9


def test_the_foxglove_layout_names_only_topics_the_log_has(head_on_flight, tmp_path: Path) -> None:
    from harness.cli import main
    from harness.replay.layout import foxglove_layout

    log_path = head_on_flight.result.log_path
    out = tmp_path / "layout.json"
    assert main(["layout", str(log_path), "--out", str(out)]) == 0
    layout = json.loads(out.read_text())
    with open(log_path, "rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None
    topics = {c.topic for c in summary.channels.values()}

    def named(node: object) -> list[str]:
        if isinstance(node, dict):
            found = [v for k, v in node.items() if k in ("followTopic", "value")]
            found += [k for k in node.get("topics", {})] if "topics" in node else []
            return found + [t for v in node.values() for t in named(v)]
        if isinstance(node, list):
            return [t for v in node for t in named(v)]
        return []

    referenced = {t.split(".")[0] for t in named(layout)}
    assert referenced and referenced <= topics, referenced - topics
    assert {p["panelType"] for p in _panels(layout)} >= {"Map", "ThreeDee", "Plot"}
    with_sensing = json.loads(foxglove_layout(["a", "b"], "a", True))
    assert any(".probability" in t for t in named(with_sensing))


def _panels(node: object) -> list[dict]:
    if isinstance(node, dict):
        here = [node] if node.get("type") == "panel" else []
        return here + [p for v in node.values() for p in _panels(v)]
    if isinstance(node, list):
        return [p for v in node for p in _panels(v)]
    return []


def test_state_and_controls_json_is_the_per_value_float_conversion_byte_for_byte(
    tmp_path: Path,
) -> None:
    """The log writes numpy values without converting each: the bytes are those of the
    plain reference, every value through float() into a list."""
    import orjson

    from harness.record.writer import LogWriter, state_message
    from harness.world.aircraft import ControlCommand
    from harness.world.state import kinematic_state

    rng = np.random.default_rng(3)
    for k in range(50):
        pos, vel = rng.normal(0, 1e4, 3), rng.normal(0, 100, 3)
        # Half with air data, as JSBSim's states have it (numpy wind, numpy density).
        wind, rho = rng.normal(0, 5, 3), np.float64(1.1)
        air = {"wind_enu_mps": wind, "density_kgm3": rho} if k % 2 else {}
        s = kinematic_state(
            float(rng.uniform(0, 300)),
            pos,
            vel,
            lat_deg=float(rng.uniform(-80, 80)),
            lon_deg=float(rng.uniform(-180, 180)),
            rates_radps=rng.normal(0, 0.1, 3),
            roll_rad=np.float64(rng.normal(0, 0.3)),
            **air,
        )
        reference = {
            "t_s": float(s.t_s),
            "pos_enu_m": [float(x) for x in s.pos_enu_m],
            "vel_enu_mps": [float(x) for x in s.vel_enu_mps],
            **{k: float(getattr(s, k)) for k in ("lat_deg", "lon_deg", "alt_msl_m")},
            **{k: float(getattr(s, k)) for k in ("roll_rad", "pitch_rad", "heading_rad")},
            "rates_radps": [float(x) for x in s.rates_radps],
            **{k: float(getattr(s, k)) for k in ("airspeed_mps", "alpha_rad", "beta_rad")},
        }
        if air:
            reference["wind_enu_mps"] = [float(x) for x in air["wind_enu_mps"]]
            reference["density_kgm3"] = float(air["density_kgm3"])
        written = orjson.dumps(state_message(s), option=orjson.OPT_SERIALIZE_NUMPY)
        assert written == orjson.dumps(reference)
    # And through the writer, with a command of numpy floats from a controller.
    log = LogWriter(tmp_path / "x.mcap", ["a"], "test")
    cmd = ControlCommand(*(np.float64(v) for v in rng.uniform(-1, 1, 3)), 0.5)
    log.aircraft("a", s, cmd, {"heading_steady": True, "altitude_ref_m": np.float64(3.25)})
    log.close()
    ((_, _, data),) = messages(tmp_path / "x.mcap", "/aircraft/a/controls")
    c = json.loads(data)
    assert c["cmd_aileron_norm"] == float(cmd.aileron_norm)
    assert c["pilot"] == {"heading_steady": True, "altitude_ref_m": 3.25}
    assert c["throttle_norm"] == [0.0]
