"""Uncorrelated-model encounters: single VFR tracks drawn from the model and paired into
encounters by importance sampling, each with its weight, as the public pairing tool does
(``docs/encounter-models.md``).

A track: the sample's speed, acceleration, vertical rate and turn rate per second, flown from
an altitude drawn uniformly in its layer; drawn again when its speed does not exceed its
vertical rate, or when it leaves the model's altitudes (500–18 000 ft AGL) or speeds.

A pair: two tracks, flown; the vertical miss at the time of closest approach (TCA) accepted
by rejection against a proposal over bins of Δh; the intruder's heading at TCA drawn with a
density proportional to the relative speed (encounter flux); the signed horizontal miss drawn
from a piecewise-uniform proposal; both tracks turned about their TCA points to their headings
there and the intruder moved by the miss at right angles to the relative velocity. The weight
w = ν · w_HMD · w_VMD undoes the proposals: ν = ∫₀^{2π} |v_rel(ψ)| dψ (the flux over headings),
w_HMD = (1 / 2·HMD_MAX) / proposal density (the true miss uniform on ±HMD_MAX) and
w_VMD = max proposal / the bin's. Every rate and ratio estimated from such encounters must be
weighted.

Frame and units as in :mod:`harness.encounters.correlated` (x north, y east, z up, SI).
"""

from dataclasses import dataclass

import numpy as np

from harness.encounters.correlated import Schedule, Track, fly, place
from harness.encounters.model_file import EncounterModel
from harness.encounters.sampler import sample
from harness.units import FT_TO_M, KT_TO_MPS, NMI_TO_M

FT, KT, NM = FT_TO_M, KT_TO_MPS, NMI_TO_M
# The altitude layers, ft AGL; the file's top edge says 12 500 ft, the model's scope and the
# pairing tool 18 000 ft (docs/encounter-models.md: the top layer taken as 5000–18 000 ft).
LAYERS_FT = ((500.0, 1200.0), (1200.0, 3000.0), (3000.0, 5000.0), (5000.0, 18000.0))
# The pairing tool's proposals (its UncorVsUncor example): Δh at TCA, ft, by bin with their
# desired proportions; the signed horizontal miss, ft, likewise.
VMD_EDGES_FT = np.array([-1500.0, -500.0, -100.0, 0.0, 100.0, 500.0, 1500.0])
VMD_PROPORTIONS = np.array([1 / 2, 1 / 1.5, 1.0, 1.0, 1 / 1.5, 1 / 2])
HMD_EDGES_FT = np.array([-18240.0, -1500.0, -500.0, 0.0, 500.0, 1500.0, 18240.0])
HMD_PROPORTIONS = np.array([1 / 1.5, 1 / 1.25, 1.0, 1.0, 1 / 1.25, 1 / 1.5])
HMD_MAX_M = 10 * NM  # the true miss taken as uniform on ±10 NM (the tool's weight)


@dataclass(frozen=True)
class TrackDraw:
    """One drawn and flown track, in its own frame (origin, heading 0 at t = 0).

    Attributes
    ----------
    track : Track
        The flown track, altitude included.
    vertical_rate_mps : numpy.ndarray
        Its per-second vertical rate [m/s], shape (T,).
    variables : dict[str, float]
        The sample's initial values in the model's units (G, A, L, v [kt], v̇ [kt/s],
        ḣ [ft/min], ψ̇ [°/s]).
    """

    track: Track
    vertical_rate_mps: np.ndarray
    variables: dict[str, float]


def draw_tracks(
    model: EncounterModel, n: int, rng: np.random.Generator, *, seconds: int, batch: int = 256
) -> list[TrackDraw]:
    """``n`` tracks of ``seconds`` seconds, drawn in batches and redrawn when unflyable."""
    out: list[TrackDraw] = []
    labels = model.initial.labels
    v_edges = model.boundaries[labels.index("v")]
    assert v_edges is not None
    v_lo, v_hi = float(v_edges[0]) * KT, float(v_edges[-1]) * KT
    z_lo, z_hi = LAYERS_FT[0][0] * FT, LAYERS_FT[-1][1] * FT
    layer = labels.index("L")
    while len(out) < n:
        s = sample(model, batch, rng, seconds=seconds, fixed={"G": 1, "A": 4})
        for k in range(batch):
            values = dict(zip(labels, s.values[k].tolist(), strict=True))
            sched = Schedule(
                speed0_mps=values["v"] * KT,
                accel_mps2=s.series("\\dot v")[k] * KT,
                vertical_rate_mps=s.series("\\dot h")[k] * FT / 60.0,
                turn_rate_radps=np.radians(s.series("\\dot \\psi")[k]),
            )
            speed = sched.speed0_mps + np.concatenate([[0.0], np.cumsum(sched.accel_mps2)])
            if np.any(speed[:-1] <= np.abs(sched.vertical_rate_mps)):
                continue  # a climb faster than the speed: not a flight
            if speed.min() <= v_lo or speed.max() > v_hi:
                continue
            lo, hi = LAYERS_FT[int(s.bins[k, layer])]  # the layer's bin, not the file's edges
            z0 = rng.uniform(lo, hi) * FT
            flown = fly(sched)
            pos = flown.pos_m.copy()
            pos[:, 2] += z0
            if pos[:, 2].min() < z_lo or pos[:, 2].max() > z_hi:
                continue
            out.append(
                TrackDraw(Track(pos, flown.heading_rad, flown.speed_mps),
                          sched.vertical_rate_mps, values)
            )  # fmt: skip
            if len(out) == n:
                break
    return out


@dataclass(frozen=True)
class PairedEncounter:
    """Two uncorrelated tracks placed into an encounter.

    Attributes
    ----------
    own, intruder : Track
        The ownship's and the intruder's tracks, the ownship at the origin at t = 0.
    weight : float
        The importance weight (ν · w_HMD · w_VMD).
    hmd_m, vmd_m : float
        The signed horizontal miss drawn and the vertical miss Δh = h_intruder − h_own at TCA
        [m].
    relative_heading_rad : float
        The intruder's heading at TCA, the ownship's being 0 [rad].
    own_vars, intruder_vars : dict[str, float]
        Each track's sample (model units).
    weights : tuple[float, float, float]
        The weight's factors (ν, w_HMD, w_VMD).
    """

    own: Track
    intruder: Track
    weight: float
    hmd_m: float
    vmd_m: float
    relative_heading_rad: float
    own_vars: dict[str, float]
    intruder_vars: dict[str, float]
    weights: tuple[float, float, float] = (1.0, 1.0, 1.0)


def _flux(s1: float, s2: float, dh: float) -> float:
    """ν = ∫₀^{2π} |v_rel(ψ)| dψ for horizontal speeds s1, s2 and a vertical-rate difference
    dh: 4 √((s1 + s2)² + dh²) E(m), m = 4 s1 s2 / ((s1 + s2)² + dh²) (E with the parameter m,
    the complete elliptic integral of the second kind)."""
    from scipy.special import ellipe

    a = (s1 + s2) ** 2 + dh * dh
    return float(4.0 * np.sqrt(a) * ellipe(4.0 * s1 * s2 / a)) if a > 0 else 0.0


def _piecewise(
    edges: np.ndarray, proportions: np.ndarray, rng: np.random.Generator
) -> tuple[float, float]:
    """A draw from the piecewise-uniform density with these bin proportions, and its density."""
    widths = np.diff(edges)
    mass = proportions / proportions.sum()
    k = int(rng.choice(mass.size, p=mass))
    x = float(rng.uniform(edges[k], edges[k + 1]))
    return x, float(mass[k] / widths[k])


def pair(
    own: TrackDraw,
    intruder: TrackDraw,
    rng: np.random.Generator,
    *,
    tca_s: int,
    max_heading_draws: int = 1000,
) -> PairedEncounter | None:
    """Place two tracks into an encounter at ``tca_s`` (None when the vertical miss is
    rejected: outside ±1500 ft, or by its bin's acceptance probability)."""
    dh_ft = (intruder.track.pos_m[tca_s, 2] - own.track.pos_m[tca_s, 2]) / FT
    k = int(np.searchsorted(VMD_EDGES_FT, dh_ft, side="right")) - 1
    if not 0 <= k < VMD_PROPORTIONS.size:
        return None
    accept = VMD_PROPORTIONS[k] / VMD_PROPORTIONS.max()
    if rng.random() >= accept:
        return None
    w_vmd = 1.0 / accept
    # Horizontal speeds at TCA and the vertical-rate difference at t = 0 (as the tool does).
    s1 = own.track.horizontal_speed_mps(tca_s, float(own.vertical_rate_mps[tca_s]))
    s2 = intruder.track.horizontal_speed_mps(tca_s, float(intruder.vertical_rate_mps[tca_s]))
    dvz = float(intruder.vertical_rate_mps[0] - own.vertical_rate_mps[0])

    def relative_speed(psi: float) -> float:
        return float(np.sqrt((s2 * np.cos(psi) - s1) ** 2 + (s2 * np.sin(psi)) ** 2 + dvz**2))

    head_on = relative_speed(np.pi)
    psi2 = np.pi
    for _ in range(max_heading_draws):  # heading density ∝ relative speed
        psi2 = float(rng.uniform(-np.pi, np.pi))
        if rng.random() * head_on <= relative_speed(psi2):
            break
    hmd_ft, density = _piecewise(HMD_EDGES_FT, HMD_PROPORTIONS, rng)
    w_hmd = (1.0 / (2.0 * HMD_MAX_M)) / (density / FT)
    a = place(own.track, tca_s, 0.0, np.zeros(2))
    w = np.array([s2 * np.cos(psi2) - s1, s2 * np.sin(psi2)])
    norm = float(np.hypot(*w))
    normal = np.array([-w[1], w[0]]) / norm if norm > 1e-9 else np.array([0.0, 1.0])
    b = place(intruder.track, tca_s, psi2, hmd_ft * FT * normal)
    nu = _flux(s1, s2, dvz)
    shift = a.pos_m[0, :2].copy()  # the ownship starts at the origin
    pa, pb = a.pos_m.copy(), b.pos_m.copy()
    pa[:, :2] -= shift
    pb[:, :2] -= shift
    return PairedEncounter(
        Track(pa, a.heading_rad, a.speed_mps),
        Track(pb, b.heading_rad, b.speed_mps),
        nu * w_hmd * w_vmd,
        hmd_ft * FT,
        dh_ft * FT,
        psi2,
        own.variables,
        intruder.variables,
        (nu, w_hmd, w_vmd),
    )


H_MIN_M = 800 * FT  # the pairing tool's initial-separation cylinder: height …
R_MIN_M = 1.5 * NM  # … and radius; an encounter starting inside it is drawn again
VMD_TOLERANCE_M = 20 * FT  # the flown vertical miss within this of the drawn one, …
HMD_TOLERANCE_M = 500 * FT  # … the horizontal within this


def encounters(
    model: EncounterModel,
    n: int,
    rng: np.random.Generator,
    *,
    tca_s: int = 150,
    seconds: int = 180,
) -> list[PairedEncounter]:
    """``n`` weighted encounters (the pairing tool's defaults: TCA 150 s into 180 s).

    A pair is drawn again when its vertical miss is rejected, when its closest horizontal
    approach comes before TCA (a turn brought the aircraft together earlier), when the flown
    misses at TCA are further than 20 ft and 500 ft from the drawn ones, or when it starts
    within 800 ft and 1.5 NM.
    """
    out: list[PairedEncounter] = []
    pool: list[TrackDraw] = []
    while len(out) < n:
        if len(pool) < 2:  # tracks in bulk: a pair in four or so is kept
            pool = draw_tracks(model, max(64, 8 * (n - len(out))), rng, seconds=seconds)
        own, intruder = pool.pop(), pool.pop()
        e = pair(own, intruder, rng, tca_s=tca_s)
        if e is None:
            continue
        d = e.intruder.pos_m - e.own.pos_m
        horizontal = np.hypot(d[:, 0], d[:, 1])
        if int(np.argmin(horizontal)) < tca_s - 1:
            continue
        if abs(d[tca_s, 2] - e.vmd_m) >= VMD_TOLERANCE_M:
            continue
        if abs(horizontal[tca_s] - abs(e.hmd_m)) >= HMD_TOLERANCE_M:
            continue
        if abs(d[0, 2]) < H_MIN_M and horizontal[0] < R_MIN_M:
            continue
        out.append(e)
    return out
