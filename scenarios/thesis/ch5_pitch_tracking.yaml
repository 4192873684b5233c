schema_version: 1
name: ch5_pitch_tracking
description: >
  Thesis chapter 5.3, "following the reference pitch angle in landing phase" (Figs. 5.8, 5.9):
  the RCAM at 80 m/s from Table 5.3's initial condition (1000 m, level) tracks Table 5.1's
  pitch reference with the energy-based controller (inner loop on pitch, energy loop on
  airspeed, no altitude loop). Table 5.1's levels are pitch relative to the trimmed level
  pitch, with two misprints corrected (level 5 is +5°, not −5°; level 6 falls 5° in 40 s to
  meet level 7's 0°); see docs/flight-control.md.
seed: 5
duration_s: 500
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 20}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: uav
    role: ownship
    model: rcam
    initial: {position: {enu_m: [1000, 0, 1000]}, heading_deg: 90, airspeed_mps: 80}
    pilot:
      type: energy
      control_hz: 60
      pitch_relative_to_trim: true
      min_settling_s: 10
      pitch_schedule:
        - {t_s: 0, pitch_deg: 0}
        - {t_s: 110, pitch_deg: 0}
        - {t_s: 150, pitch_deg: -5}
        - {t_s: 190, pitch_deg: -5}
        - {t_s: 230, pitch_deg: 5}
        - {t_s: 260, pitch_deg: 5}
        - {t_s: 300, pitch_deg: 0}
        - {t_s: 340, pitch_deg: 0}
        - {t_s: 380, pitch_deg: -6}
        - {t_s: 420, pitch_deg: -6}
        - {t_s: 450, pitch_deg: -3}
        - {t_s: 500, pitch_deg: -3}
expect:
  completes: true
  control:
    uav:
      min_elevator_deg: -25
      max_elevator_deg: 10
      min_throttle_deg: 0.5
      max_throttle_deg: 10
      min_pitch_deg: -25
      max_pitch_deg: 30
      max_pitch_rate_dps: 5
      min_airspeed_mps: 78
      max_airspeed_mps: 82
      max_pitch_error_rms_deg: 0.2
      max_pitch_error_deg: 0.5
