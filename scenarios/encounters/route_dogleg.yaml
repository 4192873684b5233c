schema_version: 1
name: route_dogleg
description: >
  The RCAM flies a route of three waypoints: 36 km north, a 60° turn right onto a 30 km leg,
  and a 30° turn onto east for 30 km. A Boeing 737 meets it head-on on the first leg and another on
  the second; unavoided, each comes within d_safe. Its planner avoids each against the leg
  it is on and hands back to the waypoints.
seed: 1
duration_s: 720
rates:
  pilot_hz: 60
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: ownship
    role: ownship
    model: rcam
    initial:
      position: {enu_m: [0, 0, 3000]}
      heading_deg: 0
      airspeed_mps: 150
    pilot:
      type: sense_and_avoid
      controller: energy
      planner: {type: dgg}
      waypoints:
        - enu_m: [0, 36000]
        - enu_m: [25980.8, 51000]
        - enu_m: [55980.8, 51000]
  - id: first
    role: intruder
    model: "737"
    initial:
      position: {enu_m: [0, 18000, 2975]}
      heading_deg: 180
      airspeed_mps: 150
  - id: second
    role: intruder
    model: "737"
    initial:
      position: {lat_deg: 46.087324, lon_deg: -72.939166, alt_msl_m: 3000}
      heading_deg: 240
      airspeed_mps: 150
link:
  sensor: {rate_hz: 5}
detect:
  rate_hz: 10
  d_safe_m: 1852
  p_na: 0.1
  lookahead_s: 120
expect:
  no_nmac: true
  min_separation_3d_m: 1200
  route: {max_final_cross_track_m: 300, max_final_heading_error_deg: 5}
  goal: {aircraft: ownship, position_enu_m: [55980.8, 51000], within_m: 500}
