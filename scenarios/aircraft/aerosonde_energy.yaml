schema_version: 1
name: aerosonde_energy
description: >
  The same smoother and energy-based controller on the small UAV: the Aerosonde (Beard &
  McLain) at 20 m/s, the thesis's chapter-6.1 cruise speed, climbs 50 m at 2 m/s and then
  turns 90° right, with its own model description (harness/control/aerosonde.py). The
  default gains were chosen on the RCAM; the 11 kg aircraft rolls far faster, so its lateral
  loop gets four to eight times the RCAM's frequencies, and the corners of its references at
  least 15 s.
seed: 3
duration_s: 120
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 20}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav
    role: ownship
    model: aerosonde
    initial: {position: {enu_m: [0, 0, 500]}, heading_deg: 0, airspeed_mps: 20}
    pilot:
      type: energy
      control_hz: 60
      min_settling_s: 15
      gains: {roll_kp_ps2: 16, roll_kd_ps: 8, heading_kp_ps2: 4, heading_kd_ps: 4}
      altitude_schedule:
        - {t_s: 10, altitude_m: 500}
        - {t_s: 35, altitude_m: 550}
      heading_changes:
        - {at_s: 50, change_deg: 90}
expect:
  completes: true
  control:
    uav:
      min_elevator_deg: -45
      max_elevator_deg: 45
      min_throttle_norm: 0
      max_throttle_norm: 1
      max_aileron_deg: 30
      max_rudder_deg: 30
      min_pitch_deg: -25
      max_pitch_deg: 20
      max_roll_deg: 45
      max_roll_rate_dps: 60
      min_airspeed_mps: 19
      max_airspeed_mps: 21
      max_altitude_error_rms_m: 1
      max_altitude_error_m: 3
      max_heading_error_deg: 2
      max_roll_error_deg: 5
      max_settled_heading_error_deg: 1
