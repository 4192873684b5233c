schema_version: 1
name: ch4_s2
description: >
  Thesis chapter 4.3.2, Scenario 2: Aircraft-A speeds up (to 170 m/s at 1 m/s²) when UAV-B starts to avoid. UAV-B (the RCAM, heading 161°) and Aircraft-A (a Boeing 737
  flown by the scripted pilot, no avoidance, heading 352°) are on a collision course at
  3000 m, the altitude where the RCAM trims at 150 m/s with throttle to spare for a 2°/s turn
  (docs/rcam-envelope.md); without avoidance they would meet 117 s in. UAV-B sees
  Aircraft-A only through ADS-B over the UDP link; its differential geometric guidance starts
  when Aircraft-A, in conflict (D_safe 1852 m), is within R = 14 km — about 70 s in, as in
  the thesis — and every heading change is smoothed for 2°/s (eq. 37) and flown by the
  energy-based controller (lateral loop, eqs. 79–80), which runs at 60 Hz.
seed: 1
duration_s: 260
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
    pilot:
      commands:
        - when_event: {aircraft: uav_b, kind: avoid}
          airspeed_mps: 170
          accel_mps2: 1.0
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
