"""What a run reports of each aircraft pair's separation (:class:`PairSummary`), and the
NMAC volume it is judged by (:class:`NmacVolume`): the types
:mod:`harness.metrics.pair_tracker` fills and :mod:`harness.metrics.separation` returns."""

from dataclasses import dataclass

NMAC_HORIZONTAL_M = 152.4  # [m] 500 ft
NMAC_VERTICAL_M = 30.48  # [m] 100 ft
# The small-UAS well clear (Weinert, Campbell, Vela, Schuldt & Kurucar 2018, "Well-clear
# recommendation for small unmanned aircraft systems based on unmitigated collision risk",
# as adopted by ASTM F3442): a cylinder of 2000 ft radius and ±250 ft, no time term.
SMALL_UAS_HORIZONTAL_M = 609.6  # [m] 2000 ft
SMALL_UAS_VERTICAL_M = 76.2  # [m] 250 ft
SMALL_UAS_MAX_WEIGHT_LB = 55.0  # a small unmanned aircraft weighs less (14 CFR 107.3)


@dataclass(frozen=True)
class NmacVolume:
    """The near mid-air collision a run is judged by: closer than ``horizontal_m`` and
    ``vertical_m`` at once.

    Attributes
    ----------
    horizontal_m, vertical_m : float
        The volume's radius and half-height [m].
    name : str
        Whose definition (``manned``: the FAA/EUROCONTROL one TCAS and DO-365 use).
    note : str
        What a reader should know about it for this run ("" for nothing).
    """

    horizontal_m: float = NMAC_HORIZONTAL_M
    vertical_m: float = NMAC_VERTICAL_M
    name: str = "manned"
    note: str = ""

    def describe(self) -> str:
        """The definition in one phrase, as the verdict names it."""
        if self.name == "manned":
            text = "NMAC: < 500 ft horizontally and < 100 ft vertically at once"
        else:
            text = (
                f"NMAC ({self.name}): < {self.horizontal_m:g} m horizontally and "
                f"< {self.vertical_m:g} m vertically at once"
            )
        return f"{text}; {self.note}" if self.note else text


MANNED_NMAC = NmacVolume()


@dataclass(frozen=True)
class PairSummary:
    """Separation minima between two aircraft over a run.

    Attributes
    ----------
    a, b : str
        Aircraft ids (``a`` is the ownship when there is one).
    min_horizontal_m, t_min_horizontal_s : float
        Minimum horizontal separation [m] and when [s].
    min_vertical_m, t_min_vertical_s : float
        Minimum vertical separation [m] and when [s].
    min_3d_m, t_min_3d_s : float
        Minimum 3-D separation [m] and when [s] — the closest point of approach.
    cpa_a_enu_m, cpa_b_enu_m : tuple[float, float, float]
        Positions of ``a`` and ``b`` at the closest point of approach [m].
    nmac : bool
        True when the pair came inside the run's NMAC volume (:class:`NmacVolume`; the
        manned 500 ft and 100 ft unless the scenario's ``metrics.nmac`` says otherwise).
    t_nmac_s : float | None
        First time of NMAC [s].
    loss_threshold_m : float
        The separation the pair counts as lost below (3-D) [m].
    time_lost_s : float
        Total time closer than ``loss_threshold_m`` [s].
    lowc : bool
        True when the pair lost DO-365 well clear at some sample.
    t_lowc_s : float | None
        First sample in loss of well clear [s].
    time_lowc_s : float
        Total time in loss of well clear [s] (each sample in loss counts the interval
        since the previous one).
    lowc_small_uas : bool
        True when the pair lost the small-UAS well clear (2000 ft horizontal and 250 ft
        vertical at once: Weinert et al. 2018, as adopted by ASTM F3442) at some sample.
    t_lowc_small_uas_s : float | None
        First sample in loss of the small-UAS well clear [s].
    time_lowc_small_uas_s : float
        Total time in loss of the small-UAS well clear [s], counted as ``time_lowc_s``.
    """

    a: str
    b: str
    min_horizontal_m: float
    t_min_horizontal_s: float
    min_vertical_m: float
    t_min_vertical_s: float
    min_3d_m: float
    t_min_3d_s: float
    cpa_a_enu_m: tuple[float, float, float]
    cpa_b_enu_m: tuple[float, float, float]
    nmac: bool
    t_nmac_s: float | None
    loss_threshold_m: float = 0.0
    time_lost_s: float = 0.0
    lowc: bool = False
    t_lowc_s: float | None = None
    time_lowc_s: float = 0.0
    lowc_small_uas: bool = False
    t_lowc_small_uas_s: float | None = None
    time_lowc_small_uas_s: float = 0.0
