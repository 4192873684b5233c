schema_version: 1
name: ch4_steady_legs
description: >
  A two-hour soak of the chapter 4 encounter's aircraft on steady legs: the RCAM (UAV-B) and
  the Boeing 737 (Aircraft-A), both flown by the harness autopilot from chapter 4's starts at
  3000 m and 150 m/s, chapter 4 courses with Aircraft-A moved 10 km east, so that they pass 9 km apart.
  They fly 1000 km and more from the origin, where the ENU up axis leans 9° from the local
  vertical: holds are judged in altitude MSL and true heading, not in ENU. The test
  tests/run/test_soak.py flies it and checks the holds and that memory stays flat.
seed: 1
duration_s: 7200
rates: {fdm_hz: 60, pilot_hz: 20, log_hz: 1}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav_b
    role: ownship
    model: rcam
    initial: {position: {enu_m: [-5713.7, 16593.9, 3000]}, heading_deg: 161, airspeed_mps: 150}
  - id: aircraft_a
    role: intruder
    model: "737"
    initial: {position: {enu_m: [12442.5, -17379.2, 3000]}, heading_deg: 352, airspeed_mps: 150}
