schema_version: 1
name: head_on_adsb
description: >
  The head-on 737 encounter seen through the MAVLink link: the intruder's state leaves as
  ADS-B_VEHICLE at 5 Hz with 10 m / 1.5 m/s / 0.01 rad noise and 0.2 s latency, crosses a real
  UDP socket, is tracked and checked for conflict (CPA and eq. 17, D_safe 1852 m); the ownship's
  telemetry and a COLLISION per threat go to a ground station on 127.0.0.1:14550. A second,
  distant intruder on a parallel track must not raise an alert.
seed: 11
duration_s: 120
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: ownship
    role: ownship
    model: "737"
    icao: 0xC0FFEE
    initial: {position: {enu_m: [0, -15000, 3000]}, heading_deg: 0, airspeed_mps: 150}
  - id: oncoming
    role: intruder
    model: "737"
    icao: 0xABC123
    initial: {position: {enu_m: [300, 15000, 3000]}, heading_deg: 180, airspeed_mps: 150}
  - id: parallel
    role: intruder
    model: global5000
    icao: 0x4B1D01
    initial: {position: {enu_m: [12000, -10000, 4000]}, heading_deg: 0, airspeed_mps: 160}
link:
  sensor: {rate_hz: 5, pos_sigma_m: 10, vel_sigma_mps: 1.5, att_sigma_rad: 0.01, latency_s: 0.2}
detect:
  rate_hz: 10
  d_safe_m: 1852
  p_na: 0.1
  lookahead_s: 120
expect:
  detection:
    all_conflicts_alerted: true
    min_warning_time_s: 60
    no_false_alerts: true
    no_link_loss: true
