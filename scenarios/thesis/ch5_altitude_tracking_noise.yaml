schema_version: 1
name: ch5_altitude_tracking_noise
description: >
  Thesis chapter 5.3, "following the reference altitude in landing phase" (Figs. 5.10, 5.11):
  with chapter 5's measurement noise (white, 0.01 rad on angles, 1.5 m/s on velocities; the
  air data low-passed with a 1 s time constant), the RCAM at 80 m/s from Table 5.3's initial
  condition (1000 m, level) tracks Table 5.2's
  altitude reference with the energy-based controller (outer loop on altitude, energy loop on
  airspeed, inner loop on the pitch the flight path needs). The run stops at 480 s, 150 m
  above the ground: Table 5.2's last level descends to 0 m at 500 s, a touchdown without
  flare that the harness would end as ground contact.
seed: 6
duration_s: 480
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 20}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav
    role: ownship
    model: rcam
    initial: {position: {enu_m: [1000, 0, 1000]}, heading_deg: 90, airspeed_mps: 80}
    pilot:
      type: energy
      control_hz: 60
      noise: {enabled: true, angle_sigma_rad: 0.01, velocity_sigma_mps: 1.5, filter_tau_s: 1.0}
      min_settling_s: 10
      altitude_schedule:
        - {t_s: 0, altitude_m: 1000}
        - {t_s: 110, altitude_m: 1000}
        - {t_s: 190, altitude_m: 500}
        - {t_s: 300, altitude_m: 900}
        - {t_s: 380, altitude_m: 900}
        - {t_s: 500, altitude_m: 0}
expect:
  completes: true
  control:
    uav:
      min_elevator_deg: -25
      max_elevator_deg: 10
      min_throttle_deg: 0.5
      max_throttle_deg: 10
      min_pitch_deg: -25
      max_pitch_deg: 30
      max_pitch_rate_dps: 5
      min_airspeed_mps: 78
      max_airspeed_mps: 82
      max_altitude_error_rms_m: 5
      max_altitude_error_m: 10
