schema_version: 1
name: ch4_simultaneous
description: >
  Two conflicts at once: chapter 4's scenario 1 (UAV-B, the RCAM, against Aircraft-A head-on
  at 150 m/s) with a second Boeing 737, Aircraft-B2, coming in from UAV-B's left to cross its
  track at the same time. Both are threats of one manoeuvre: the differential geometric
  guidance sizes its right turn to miss both by D_safe, and turns back only when both are
  clear.
seed: 1
duration_s: 330
rates: {pilot_hz: 60}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav_b
    role: ownship
    model: rcam
    icao: 0xC0FFEE
    initial: {position: {enu_m: [-5713.7, 16593.9, 3000]}, heading_deg: 161, airspeed_mps: 150}
    pilot:
      type: sense_and_avoid
      planner: {type: dgg, detection_range_m: 14000, margin: 1.05}
      max_heading_rate_dps: 2
      controller: energy
  - id: aircraft_a
    role: intruder
    model: "737"
    icao: 0xA0000A
    initial: {position: {enu_m: [2442.5, -17379.2, 3000]}, heading_deg: 352, airspeed_mps: 150}
  - id: aircraft_b2
    role: intruder
    model: "737"
    icao: 0xA0000B
    initial: {position: {enu_m: [18119.2, 4969.8, 3000]}, heading_deg: 251, airspeed_mps: 150}
link:
  sensor: {rate_hz: 5}
detect: {rate_hz: 10, d_safe_m: 1852, p_na: 0.1, lookahead_s: 120}
expect:
  min_separation_3d_m: 1852
  max_loss_of_separation_s: 0
  route: {max_final_cross_track_m: 200, max_final_heading_error_deg: 2}
  control:
    uav_b:   # the RCAM's limits (aircraft/rcam/limits.yaml): no saturation, roll ±25°, ±3°/s
      max_saturated_fraction: 0
      max_roll_deg: 25
      max_roll_rate_dps: 3
      min_airspeed_mps: 145
      max_airspeed_mps: 155
