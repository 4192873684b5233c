"""Gains of the energy-based controller, with their defaults (scenario parameters).

The thesis gives no values. The defaults were chosen on the JSBSim RCAM at 80 m/s and 1000 m
(docs/flight-control.md) and are written so that they mean the same on any aircraft: the
inner loop's K_d and the lateral C_p, C_d are scaled by the aircraft's inertia, the outer
loop's elevator gains by K_d ζ / M_θ,δe (pitch per metre), and the throttle gains are
specific forces converted by the aircraft's thrust model.
"""

from dataclasses import dataclass


@dataclass(frozen=True)
class EnergyGains:
    """Gains of eqs. (52)–(62) and (79)–(80).

    Attributes
    ----------
    pitch_zeta_ps : float
        ζ of e_i = θ̇ − θ̇_d + ζ(θ − θ_d), eq. (52) [1/s].
    pitch_kd_ps : float
        K_d / I_y of eq. (52): e_i decays as e^{−(K_d/I_y) t} [1/s].
    pitch_ki_ps3 : float
        Integral of the pitch error subtracted from eq. (53)'s θ̈ (not in the thesis): the
        robustness term that removes the steady pitch error a plant differing from the
        model leaves (docs/weather.md), when pitch is tracked without the altitude loop
        (whose eq. 61 integral does that job). The error dynamics become
        s³ + (ζ + K_d) s² + K_d ζ s + K_i, stable for K_i < (ζ + K_d) K_d ζ (12 by default)
        [1/s³]; 0 is the thesis's loop.
    throttle_pitch_mps2_per_rad : float
        K5 of eq. (54), as a specific force per radian of pitch error [m/s²/rad].
    throttle_pitch_rate_mps2_per_radps : float
        K6 of eq. (54), per rad/s of pitch-rate error [m/s²/(rad/s)].
    speed_kds_ps : float
        K_ds of eqs. (57)–(58): the speed error decays as e^{−K_ds t} [1/s].
    gust_speed_kds_ps : float
        K_ds while the air moves against its low-pass (gusts, turbulence;
        ``speed_gust_tau_s``): what the gust split leaves in the speed error is the speed
        each gust's drag gives and takes, which the aircraft's own drag restores; half the
        calm gain keeps the throttle off its stops (docs/weather.md) [1/s].
    speed_ki_ps2 : float
        Integral of the speed error added to eq. (57) (with anti-windup) [1/s²].
    thrust_filter_tau_s : float
        Time constant of a first-order low-pass on the specific-force demand of eqs. (54),
        (57), (62) before it becomes thrust (not in the thesis: gust rejection, see
        docs/weather.md) [s]; 0, the default, is the thesis's loop. Off by default: at 2 s
        it cut the throttle saturation of ch4_s1 in light turbulence from 9.7 % to 6.8 % of
        the ticks, but its lag lets ch5_altitude_tracking_noise's airspeed dip below 78 m/s.
    speed_gust_tau_s : float
        Time constant of the low-pass that separates the steady wind from the gusts in the
        speed loop (not in the thesis: gust rejection, docs/weather.md). The speed error of
        eq. (57) is taken against the airspeed the aircraft would have in the low-passed
        air mass, V − (|v − w| − |v − w̄|), with v the ground velocity, w the air mass's
        velocity and w̄ its low-pass: the engines then answer the wind's slow changes and the
        aircraft's own speed, not each gust's. In calm air or a steady wind w̄ = w and the
        loop is the thesis's exactly; 0 turns it off [s].
    gust_thrust_filter_tau_s : float
        Time constant of a first-order low-pass on eq. (57)'s drag and weight terms
        (D/m + g sin γ), applied only while the air mass moves against its low-pass (gusts,
        turbulence; ``speed_gust_tau_s``): what the gust split leaves of each gust's drag
        and climb passes within seconds, and at 150 m/s and 3000 m the RCAM has 15 % of its
        thrust to spare. Calm air and a steady wind never apply it [s]; 0 turns it off.
    idle_reserve_fraction : float
        The throttle's reserve above idle, as a fraction of its range, inside which the
        altitude loop's elevator takes the energy the engines will not shed (not in the
        thesis: total-energy control's answer to a thrust limit, ``harness.control.reserve``,
        docs/weather.md); 0 is the thesis's loop. The RCAM's 10 % (0.95° above its 0.5° idle)
        is below the 1.6° of chapter 5's steepest calm descent.
    full_reserve_fraction : float
        The same below full throttle, where the elevator gives up height for the energy the
        engines will not add; 0, the default, is the thesis's loop (chapter 4's turns fly
        within 10 % of the RCAM's stop in calm air).
    reserve_pitch_gain : float
        k of the reserve's trade: the path is raised by k s / g for a surplus s [m/s²] the
        engines will not shed [-].
    pitch_rate_margin_radps : float
        The inner loop's pitch-rate protection (not in the thesis:
        ``harness.control.reserve``): the pitch rate eq. (53) steers to, θ̇_d − ζ(θ − θ_d)
        (with the outer loop's command counted in the error), is held within the aircraft's
        pitch-rate limit less this margin [rad/s]; negative turns it off.
    altitude_k1_rad_per_m : float
        K1 of eq. (61) as pitch per metre of altitude error [rad/m].
    altitude_k2_rad : float
        K2 of eq. (61): the bound of the tanh integral term, as pitch [rad].
    altitude_integral_scale_per_m_s : float
        The 0.1 inside eq. (61)'s tanh [1/(m·s)].
    altitude_k3_rad_per_mps : float
        K3 of eq. (61) as pitch per m/s of climb-rate error [rad/(m/s)].
    altitude_k4_mps2_per_m : float
        K4 of eq. (62), as a specific force per metre of altitude error [m/s²/m] (negative:
        more thrust when low).
    roll_kp_ps2, roll_kd_ps : float
        C_p and C_d of eqs. (79)–(80) for φ, divided by the roll inertia [1/s², 1/s].
    heading_kp_ps2, heading_kd_ps : float
        The same for ψ [1/s², 1/s].
    lateral_observer_tau_s : float
        Time constant of the disturbance observer on the lateral law's body accelerations
        (not in the thesis: the turbulence's rolling moments and a mismatched plant,
        ``harness.control.disturbance``, docs/weather.md) [s]; 0 is the thesis's law.
    pitch_observer_tau_s : float
        The same observer on the pitch inner loop's body q̇ (eq. 53's moment inversion),
        the outer loop's elevator (eq. 61) counted as asked for [s]; 0, the default, is the
        thesis's loop. At 0.02 s it took ch5_pitch_tracking in moderate turbulence from
        0.38° to 0.014° RMS, but put ch6_mdp3d_landing's throttle (seed 10, with the
        measurement noise) 0.013° under its idle stop (docs/weather.md).
    """

    pitch_zeta_ps: float = 1.0
    pitch_kd_ps: float = 3.0
    pitch_ki_ps3: float = 0.5
    throttle_pitch_mps2_per_rad: float = 0.0
    throttle_pitch_rate_mps2_per_radps: float = 0.0
    speed_kds_ps: float = 0.3
    gust_speed_kds_ps: float = 0.15
    speed_ki_ps2: float = 0.01
    thrust_filter_tau_s: float = 0.0
    speed_gust_tau_s: float = 10.0
    gust_thrust_filter_tau_s: float = 2.0
    idle_reserve_fraction: float = 0.1
    full_reserve_fraction: float = 0.0
    reserve_pitch_gain: float = 7.0
    pitch_rate_margin_radps: float = 0.013089969389957471  # 0.75°/s
    altitude_k1_rad_per_m: float = 0.004
    altitude_k2_rad: float = 0.01
    altitude_integral_scale_per_m_s: float = 0.1
    altitude_k3_rad_per_mps: float = 0.02
    altitude_k4_mps2_per_m: float = -0.01
    roll_kp_ps2: float = 1.0
    roll_kd_ps: float = 2.0
    heading_kp_ps2: float = 0.5
    heading_kd_ps: float = 1.5
    lateral_observer_tau_s: float = 0.02
    pitch_observer_tau_s: float = 0.0
