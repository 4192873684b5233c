schema_version: 1
name: crossing
description: >
  A Boeing 737 flying north and a Bombardier Global 5000 flying west cross at right angles
  at the same altitude; the Global 5000 passes about 1 km behind the 737.
seed: 1
duration_s: 150
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: ownship
    role: ownship
    model: "737"
    initial:
      position: {enu_m: [0, -15000, 4000]}
      heading_deg: 0
      airspeed_mps: 150
  - id: crosser
    role: intruder
    model: global5000
    initial:
      position: {enu_m: [16000, -1000, 4000]}
      heading_deg: 270
      airspeed_mps: 160
expect:
  no_nmac: true
  min_separation_3d_m: 500
  max_min_separation_3d_m: 3000
  tracking:
    ownship: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
    crosser: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
