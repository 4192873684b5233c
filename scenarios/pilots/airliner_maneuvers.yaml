schema_version: 1
name: airliner_maneuvers
description: >
  A Boeing 737 flown through the pilot's repertoire: a 90° right turn at 2°/s, a 300 m climb,
  a 10 m/s speed-up, a left turn back while descending, and a slow-down. The expect: block
  holds the pilot to ±1° heading, ±15 m altitude and ±2 m/s airspeed whenever a target is
  steady, overshoots included.
seed: 1
duration_s: 330
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: jet
    role: ownship
    model: "737"
    initial:
      position: {enu_m: [0, 0, 3000]}
      heading_deg: 0
      airspeed_mps: 150
    pilot:
      commands:
        - {at_s: 20, heading_deg: 90, turn_rate_dps: 2}
        - {at_s: 90, altitude_m: 3300, climb_rate_mps: 8}
        - {at_s: 160, airspeed_mps: 160, accel_mps2: 0.5}
        - {at_s: 220, heading_deg: 300, turn_rate_dps: 2, turn_direction: left}
        - {at_s: 220, altitude_m: 3000, climb_rate_mps: 8}
        - {at_s: 290, airspeed_mps: 150, accel_mps2: 0.5}
expect:
  tracking:
    jet: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
