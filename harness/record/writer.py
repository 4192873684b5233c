"""The run's MCAP log: JSON channels with JSON Schemas, Foxglove channels, metadata, summary.

The file is written under a temporary name (``.part``) and renamed when finished, so a file
with the final name is always a complete, readable MCAP.
"""

import contextlib
import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any, BinaryIO

import foxglove.messages as fm
import numpy as np
import orjson
from mcap.writer import CompressionType

from harness.errors import LogError
from harness.record import channels as ch
from harness.record.foxglove_encode import (
    frame_transforms,
    location_fix,
    log_time_ns,
    timestamp,
)
from harness.record.live import LiveServer, LiveTee
from harness.record.mcap_fast import FastWriter
from harness.world.aircraft import ControlCommand
from harness.world.state import AircraftState

_JSON_OPTIONS = orjson.OPT_SERIALIZE_NUMPY


def _json_bytes(obj: dict[str, Any]) -> bytes:
    # orjson writes the shortest round-trip repr of each float (so the same run gives the
    # same bytes) and writes NaN as null. numpy float64 scalars and arrays are written as
    # the Python floats they equal, digit for digit, so no value needs a float() first.
    return orjson.dumps(obj, option=_JSON_OPTIONS)


def _vec(v: "np.ndarray | Sequence[float]") -> list[float]:
    return v.tolist() if isinstance(v, np.ndarray) else [float(x) for x in v]


def state_message(s: AircraftState) -> dict[str, Any]:
    """The JSON object logged on ``/aircraft/<id>/state``: the fields of
    ``channels.STATE_SCHEMA``; the air mass's ``wind_enu_mps`` and the ``density_kgm3`` only
    when the state carries air data (every JSBSim state does; hand-made ones do not)."""
    msg: dict[str, Any] = {
        "t_s": float(s.t_s),
        "pos_enu_m": _vec(s.pos_enu_m),
        "vel_enu_mps": _vec(s.vel_enu_mps),
        "lat_deg": s.lat_deg,
        "lon_deg": s.lon_deg,
        "alt_msl_m": s.alt_msl_m,
        "roll_rad": s.roll_rad,
        "pitch_rad": s.pitch_rad,
        "heading_rad": s.heading_rad,
        "rates_radps": _vec(s.rates_radps),
        "airspeed_mps": s.airspeed_mps,
        "alpha_rad": s.alpha_rad,
        "beta_rad": s.beta_rad,
    }
    if s.wind_enu_mps is not None:
        msg["wind_enu_mps"] = _vec(s.wind_enu_mps)
    if s.density_kgm3 is not None:
        msg["density_kgm3"] = s.density_kgm3
    return msg


CHUNK_BYTES = 256 * 1024  # [B] uncompressed data per MCAP chunk


class LogWriter:
    """Writes one run's MCAP log.

    Parameters
    ----------
    path : pathlib.Path
        Final file name; the file is written as ``<path>.part`` until :meth:`close`.
    aircraft_ids : list[str]
        Aircraft whose channels to register.
    library : str
        Written into the MCAP header.
    reference_ids : list[str] | None
        Aircraft whose pilots log a flight controller's reference (all when None); the
        others get no ``/aircraft/<id>/reference`` channel, rather than an empty one.
    live : LiveServer | None
        A Foxglove WebSocket server to send every channel and message to as well
        (``harness.record.live``); None sends nothing.

    Raises
    ------
    LogError
        When the file cannot be created.
    """

    def __init__(
        self,
        path: Path,
        aircraft_ids: list[str],
        library: str,
        reference_ids: list[str] | None = None,
        live: LiveServer | None = None,
    ) -> None:
        self.path = path
        self.part = path.with_name(path.name + ".part")
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            self._file: BinaryIO = open(self.part, "wb")  # noqa: SIM115 - closed in close()
        except OSError as exc:
            raise LogError(f"cannot write the log {path}: {exc.strerror or exc}") from None
        # Chunks of 256 kiB, not the default 1 MiB: a run killed outright (SIGKILL) loses
        # at most the chunk being filled and the one being compressed, a few simulated
        # seconds (harness.replay.salvage).
        mcap = FastWriter(self._file, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
        self._w: FastWriter | LiveTee = mcap if live is None else live.tee(mcap)
        self._w.start(profile="", library=library)
        self._seq: dict[int, int] = {}
        self._channels: dict[str, int] = {}
        json_schemas = {
            "state": self._schema("harness.AircraftState", ch.STATE_SCHEMA),
            "controls": self._schema("harness.Controls", ch.CONTROLS_SCHEMA),
            "reference": self._schema("harness.Reference", ch.REFERENCE_SCHEMA),
        }
        loc = fm.LocationFix.get_schema()
        loc_id = self._w.register_schema(loc.name, loc.encoding, loc.data)
        tf = fm.FrameTransforms.get_schema()
        tf_id = self._w.register_schema(tf.name, tf.encoding, tf.data)
        for a in aircraft_ids:
            self._channel(ch.state_topic(a), json_schemas["state"])
            self._channel(ch.controls_topic(a), json_schemas["controls"])
            if reference_ids is None or a in reference_ids:
                self._channel(ch.reference_topic(a), json_schemas["reference"])
            self._channel(ch.location_topic(a), loc_id, "protobuf")
        self._channel(ch.TF_TOPIC, tf_id, "protobuf")
        # Each aircraft's state, controls and location channel ids, looked up once.
        self._aircraft_channels = {
            a: (
                self._channels[ch.state_topic(a)],
                self._channels[ch.controls_topic(a)],
                self._channels[ch.location_topic(a)],
            )
            for a in aircraft_ids
        }
        scene = fm.SceneUpdate.get_schema()
        self._channel(
            ch.SCENE_TOPIC,
            self._w.register_schema(scene.name, scene.encoding, scene.data),
            "protobuf",
        )
        self._channel(ch.EVENTS_TOPIC, self._schema("harness.Event", ch.EVENT_SCHEMA))
        self._channel(ch.SUMMARY_TOPIC, self._schema("harness.RunSummary", ch.SUMMARY_SCHEMA))
        self._closed = False
        # The first write that failed (a full disk, say): nothing more is written after it.
        self.failed: OSError | None = None

    def register_json(self, topic: str, schema: dict[str, Any]) -> None:
        """Register a further JSON channel (its schema's ``title`` names it)."""
        self._channel(topic, self._schema(str(schema.get("title", topic)), schema))

    def _schema(self, name: str, schema: dict[str, Any]) -> int:
        return self._w.register_schema(name, "jsonschema", json.dumps(schema).encode())

    def _channel(self, topic: str, schema_id: int, encoding: str = "json") -> None:
        self._channels[topic] = self._w.register_channel(topic, encoding, schema_id)

    def _add(self, topic: str, t_s: float, data: bytes) -> None:
        self._add_at(self._channels[topic], log_time_ns(t_s), data)

    def _add_at(self, cid: int, t_ns: int, data: bytes) -> None:
        if self.failed is not None:
            return
        seq = self._seq.get(cid, 0)
        self._seq[cid] = seq + 1
        try:
            self._w.add_message(cid, t_ns, data, t_ns, seq)
        except OSError as exc:  # the run goes on; close() says the log was not written
            self.failed = exc

    def metadata(self, name: str, data: dict[str, str]) -> None:
        """Add a metadata record."""
        if self.failed is not None:
            return
        try:
            self._w.add_metadata(name, data)
        except OSError as exc:
            self.failed = exc

    def json(self, topic: str, t_s: float, obj: dict[str, Any]) -> None:
        """Log a JSON message on a registered topic at simulation time ``t_s`` [s]."""
        # _add(topic, t_s, _json_bytes(obj)), two calls fewer: thousands of these a run.
        t_ns = ch.LOG_EPOCH_NS + round(t_s * 1e9)
        self._add_at(self._channels[topic], t_ns, orjson.dumps(obj, option=_JSON_OPTIONS))

    def aircraft(
        self,
        aircraft_id: str,
        s: AircraftState,
        cmd: ControlCommand | None,
        pilot: dict[str, float | bool] | None = None,
    ) -> None:
        """Log one aircraft's state, controls (with its pilot's targets) and location fix."""
        state_id, controls_id, location_id = self._aircraft_channels[aircraft_id]
        t_ns = ch.LOG_EPOCH_NS + round(s.t_s * 1e9)  # log_time_ns, inline
        self._add_at(state_id, t_ns, _json_bytes(state_message(s)))
        c = s.controls
        controls: dict[str, Any] = {
            "t_s": float(s.t_s),
            "aileron_rad": c.aileron_rad,
            "elevator_rad": c.elevator_rad,
            "rudder_rad": c.rudder_rad,
            "throttle_norm": c.throttle_norm,
        }
        if cmd is not None:
            controls["cmd_aileron_norm"] = cmd.aileron_norm
            controls["cmd_elevator_norm"] = cmd.elevator_norm
            controls["cmd_rudder_norm"] = cmd.rudder_norm
            controls["cmd_throttle_norm"] = cmd.throttle_norm
        if pilot is not None:
            controls["pilot"] = pilot
        self._add_at(controls_id, t_ns, _json_bytes(controls))
        self._add_at(location_id, t_ns, location_fix(t_ns, aircraft_id, s))

    def transforms(self, t_s: float, states: dict[str, AircraftState]) -> None:
        """Log ENU → aircraft frame transforms (aircraft frames are x forward, y left, z up)."""
        t_ns = log_time_ns(t_s)
        self._add_at(self._channels[ch.TF_TOPIC], t_ns, frame_transforms(t_ns, states))

    def scene(self, t_s: float, aircraft_ids: list[str], safety_radius_m: float) -> None:
        """Log, once, a Foxglove scene that follows the aircraft frames: an arrow along each
        aircraft's nose and a translucent sphere of ``safety_radius_m`` [m] around it, so
        the 3D panel shows the encounter and when two safety bounds touch."""
        stamp = _timestamp(t_s)
        identity = fm.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)
        entities = []
        for k, aid in enumerate(aircraft_ids):
            r, g, b = _PALETTE[k % len(_PALETTE)]
            entities.append(
                fm.SceneEntity(
                    timestamp=stamp,
                    frame_id=aid,
                    id=aid,
                    frame_locked=True,
                    arrows=[
                        fm.ArrowPrimitive(
                            pose=fm.Pose(
                                position=fm.Vector3(x=-300.0, y=0.0, z=0.0), orientation=identity
                            ),
                            shaft_length=450.0,
                            shaft_diameter=60.0,
                            head_length=150.0,
                            head_diameter=150.0,
                            color=fm.Color(r=r, g=g, b=b, a=1.0),
                        )
                    ],
                    spheres=[
                        fm.SpherePrimitive(
                            pose=fm.Pose(
                                position=fm.Vector3(x=0.0, y=0.0, z=0.0), orientation=identity
                            ),
                            size=fm.Vector3(
                                x=2 * safety_radius_m, y=2 * safety_radius_m, z=2 * safety_radius_m
                            ),
                            color=fm.Color(r=r, g=g, b=b, a=0.15),
                        )
                    ],
                )
            )
        self._add(ch.SCENE_TOPIC, t_s, fm.SceneUpdate(entities=entities).encode())

    def close(self) -> Path:
        """Finish the MCAP and move it to its final name; returns that name.

        Raises
        ------
        LogError
            A write failed (during the run or now: a full disk, a lost mount). The log is
            not finished; what reached the disk stays in ``NAME.mcap.part``, which
            ``harness recover`` salvages.
        """
        if self._closed:
            return self.path
        self._closed = True
        if self.failed is None:
            try:
                self._w.finish()
                self._file.close()
                os.replace(self.part, self.path)
                return self.path
            except OSError as exc:
                self.failed = exc
        with contextlib.suppress(OSError):  # the same failure again: nothing more to write
            self._file.close()
        size = self.part.stat().st_size if self.part.exists() else 0
        raise LogError(
            f"the log could not be written: {self.failed.strerror or self.failed}; the run "
            f"went on without it; the {size} bytes written are in {self.part} (harness "
            "recover salvages what is whole)"
        )

    def discard(self) -> None:
        """Abandon the file (used only when nothing was simulated)."""
        if not self._closed:
            self._closed = True
            self._file.close()
            self.part.unlink(missing_ok=True)


_PALETTE = (
    (0.12, 0.47, 0.71),
    (1.0, 0.5, 0.05),
    (0.17, 0.63, 0.17),
    (0.84, 0.15, 0.16),
    (0.58, 0.4, 0.74),
    (0.55, 0.34, 0.29),
)


def _timestamp(t_s: float) -> fm.Timestamp:
    return timestamp(log_time_ns(t_s))
