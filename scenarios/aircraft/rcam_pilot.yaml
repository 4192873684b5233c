schema_version: 1
name: rcam_pilot
description: >
  The GARTEUR RCAM (the thesis's UAV plant) flown by the harness pilot at the thesis's two
  operating points: at 80 m/s and 1000 m (chapters 5 and 6.2) a 90° right turn, a 100 m climb
  and a 5 m/s speed-up; a second RCAM at 150 m/s and 3000 m (chapter 4, see
  docs/rcam-envelope.md) does a 60° left turn and a speed-up, 5 km to the east.
seed: 1
duration_s: 300
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: slow
    role: ownship
    model: rcam
    initial: {position: {enu_m: [0, 0, 1000]}, heading_deg: 0, airspeed_mps: 80}
    pilot:
      commands:
        - {at_s: 20, heading_deg: 90, turn_rate_dps: 2}
        - {at_s: 100, altitude_m: 1100, climb_rate_mps: 3}
        - {at_s: 180, airspeed_mps: 85, accel_mps2: 0.3}
  - id: fast
    role: intruder
    model: rcam
    initial: {position: {enu_m: [5000, -20000, 3000]}, heading_deg: 0, airspeed_mps: 150}
    pilot:
      commands:
        - {at_s: 20, heading_deg: 300, turn_rate_dps: 2, turn_direction: left}
        - {at_s: 150, airspeed_mps: 155, accel_mps2: 0.3}
expect:
  tracking:
    slow: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
    fast: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
