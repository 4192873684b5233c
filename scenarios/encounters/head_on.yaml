schema_version: 1
name: head_on
description: >
  Two Boeing 737s head-on at the same altitude, 150 m/s each, 30 km apart: with no avoidance
  they pass within metres of each other (an NMAC) about 100 s in.
seed: 1
duration_s: 140
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: ownship
    role: ownship
    model: "737"
    initial:
      position: {enu_m: [0, -15000, 3000]}
      heading_deg: 0
      airspeed_mps: 150
  - id: intruder
    role: intruder
    model: "737"
    initial:
      position: {enu_m: [20, 15000, 3000]}
      heading_deg: 180
      airspeed_mps: 150
expect:
  no_nmac: false
  max_min_separation_3d_m: 200
  tracking:
    ownship: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
    intruder: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
