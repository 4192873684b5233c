schema_version: 1
name: ch6_turn
description: >
  Thesis chapter 6.2.3, segment 2 of the landing (Fig. 6.11): after level flight at 920 m and
  80 m/s (Table 6.2: heading 0, wings level), a coordinated left turn through 85° ("a
  coordinated left turn with heading angle of 85°") to heading 275°, at constant altitude.
  The flatness smoother picks the settling time from the RCAM's roll (±25°) and roll-rate
  (±3°/s) limits (eqs. 75–78, at 90 % of them); the energy-based controller flies it with
  the lateral loop of eqs. (79)–(80) and the longitudinal loops of chapter 5 holding 920 m.
seed: 7
duration_s: 200
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 20}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav
    role: ownship
    model: rcam
    initial: {position: {enu_m: [0, 0, 920]}, heading_deg: 0, airspeed_mps: 80}
    pilot:
      type: energy
      control_hz: 60
      limit_fraction: 0.9
      heading_changes:
        - {at_s: 10, change_deg: -85}
expect:
  completes: true
  control:
    uav:
      min_elevator_deg: -25
      max_elevator_deg: 10
      min_throttle_deg: 0.5
      max_throttle_deg: 10
      max_aileron_deg: 25
      max_rudder_deg: 30
      max_roll_deg: 25
      max_roll_rate_dps: 3
      max_settled_heading_error_deg: 1
      max_altitude_error_m: 10
      min_airspeed_mps: 78
      max_airspeed_mps: 82
      max_roll_error_deg: 1.5
      max_heading_error_deg: 1
