schema_version: 1
name: aerosonde_pilot
description: >
  The Aerosonde small UAV flown by the harness pilot at chapter 6.1's speeds: an ownship at
  20 m/s turns 90°, climbs 50 m and speeds up to 25 m/s; an intruder at 15 m/s holds its
  course 300 m to the west.
seed: 1
duration_s: 240
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav
    role: ownship
    model: aerosonde
    initial: {position: {enu_m: [0, 0, 300]}, heading_deg: 0, airspeed_mps: 20}
    pilot:
      commands:
        - {at_s: 20, heading_deg: 90, turn_rate_dps: 3}
        - {at_s: 90, altitude_m: 350, climb_rate_mps: 1.5}
        - {at_s: 160, airspeed_mps: 25, accel_mps2: 0.3}
  - id: slow_intruder
    role: intruder
    model: aerosonde
    initial: {position: {enu_m: [-300, 0, 300]}, heading_deg: 0, airspeed_mps: 15}
expect:
  no_nmac: true
  tracking:
    uav: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
    slow_intruder: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
