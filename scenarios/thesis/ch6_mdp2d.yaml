schema_version: 1
name: ch6_mdp2d
description: >
  Thesis chapter 6.1 end to end: the Aerosonde at 20 m/s, 300 m up, crosses the 800 m × 800 m
  area (40 × 40 cells of 20 m, its south-west corner at the ENU origin) from (90, 90) m on a
  heading of 45° to the goal cell at (710, 710) m, flown by the sense-and-avoid pilot with the
  energy-based controller (lateral loop of eqs. 79–80) and the thesis's measurement noise
  (0.01 rad on the angles, 1.5 m/s on the velocities). Three Aerosondes at 15 m/s, level at
  300 m, on straight original trajectories without avoidance and seen only through ADS-B,
  pass the predicted conflict points of harness.plan.mdp.problems.LAYOUT_2D when the ownship
  would reach them on its straight route (Fig. 6.3's positions are not in the text): the
  first crosses from the east through (230, 250) m at 10.6 s, the second comes head-on down
  the diagonal through (410, 390) m at 21.9 s, the third crosses from the north through
  (570, 590) m at 34.6 s. Without avoidance each comes within d_safe = 60 m. The grid-MDP
  planner re-solves at 2 Hz and when the threats change; the policy's path, cut to its
  corners, is tracked: its course smoothed as one timed flatness reference within the roll
  limits (eqs. 75–78, corners closer than a turn merged), fed forward to the lateral loop and
  corrected across and along track at 60 Hz (harness.pilots.path_tracker).
seed: 11
duration_s: 75
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 10}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav
    role: ownship
    model: aerosonde
    icao: 0xA0A001
    initial: {position: {enu_m: [90, 90, 300]}, heading_deg: 45, airspeed_mps: 20}
    pilot:
      type: sense_and_avoid
      controller: energy
      path_lookahead_s: 4
      path_aim_tolerance_deg: 0.25
      path_reach_m: 10
      path_settle_tolerance_deg: 3
      path_limit_fraction: 0.6
      path_following: track
      planner:
        type: mdp
        cells: [40, 40]
        cell_m: 20
        area_origin_enu_m: [0, 0]
        goal_enu_m: [710, 710]
        window_s: 3
        window_points: 5
        replan_hz: 2
        detection_range_m: 800
        goal_reach_m: 30
      energy:
        control_hz: 60
        min_settling_s: 15
        # The speed loop as quick as the tracker's along-track loop it serves (k_a = 1/s; the
        # controller's default 0.3/s lags it: docs/planning-mdp2d.md shows both).
        gains: {roll_kp_ps2: 16, roll_kd_ps: 8, heading_kp_ps2: 4, heading_kd_ps: 4, speed_kds_ps: 1.0}
        noise: {enabled: true, angle_sigma_rad: 0.01, velocity_sigma_mps: 1.5, filter_tau_s: 1.0}
  - id: intruder1
    role: intruder
    model: aerosonde
    icao: 0xA0B001
    initial: {position: {enu_m: [389.1, 250, 300]}, heading_deg: 270, airspeed_mps: 15}
    pilot: {type: autopilot}
  - id: intruder2
    role: intruder
    model: aerosonde
    icao: 0xA0B002
    initial: {position: {enu_m: [642.5, 622.5, 300]}, heading_deg: 225, airspeed_mps: 15}
    pilot: {type: autopilot}
  - id: intruder3
    role: intruder
    model: aerosonde
    icao: 0xA0B003
    initial: {position: {enu_m: [570, 1109.7, 300]}, heading_deg: 180, airspeed_mps: 15}
    pilot: {type: autopilot}
link:
  sensor: {rate_hz: 5}
detect: {rate_hz: 10, d_safe_m: 60, p_na: 0.1, lookahead_s: 60}
expect:
  completes: true
  min_separation_3d_m: 60
  goal: {aircraft: uav, position_enu_m: [710, 710], within_m: 30}
  control:
    uav:
      min_elevator_deg: -45
      max_elevator_deg: 45
      min_throttle_norm: 0
      max_throttle_norm: 1
      max_aileron_deg: 30
      max_rudder_deg: 30
      max_roll_deg: 45
      max_roll_rate_dps: 60
      max_saturated_fraction: 0
