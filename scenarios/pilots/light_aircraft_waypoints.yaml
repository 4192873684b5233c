schema_version: 1
name: light_aircraft_waypoints
description: >
  A Cessna 172 flies a square of four waypoints 4 km apart, climbing 100 m on the second leg
  and slowing to 50 m/s on the third; the expect: block bounds the altitude and airspeed holds.
seed: 1
duration_s: 360
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: cessna
    role: ownship
    model: c172p
    initial:
      position: {enu_m: [0, 0, 1000]}
      heading_deg: 0
      airspeed_mps: 55
    pilot:
      waypoint_radius_m: 300
      waypoints:
        - {enu_m: [0, 4000], turn_rate_dps: 3}
        - {enu_m: [4000, 4000], altitude_m: 1100, turn_rate_dps: 3}
        - {enu_m: [4000, 0], airspeed_mps: 50, turn_rate_dps: 3}
        - {enu_m: [0, 0], turn_rate_dps: 3}
expect:
  tracking:
    cessna: {max_altitude_error_m: 15, max_airspeed_error_mps: 2}
