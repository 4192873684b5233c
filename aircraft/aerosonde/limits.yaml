# Limits of the project's Aerosonde, in degrees (harness/world/limits.py converts to radians).
# Beard & McLain's parameter set gives no limits; these are this model's choices:
# - surfaces: the ends of the normalised commands in aerosonde.xml (tests/world/test_limits.py
#   checks); elevator +-45 deg because the book's C_m0 and C_malpha need about -39 deg to trim
#   at 15 m/s and 1000 m; aileron and rudder +-30 deg, typical of small-UAV servo throws;
# - states: a small-UAV autopilot envelope in the range of ArduPilot Plane's attitude limits
#   (pitch -25 ... +20 deg, bank 45 deg) with rate limits of 30 deg/s (pitch) and 60 deg/s (roll).
source: "project choices (README.md): surfaces as in aerosonde.xml; states a typical small-UAV autopilot envelope"
aileron_max_deg: 30.0
elevator_min_deg: -45.0
elevator_max_deg: 45.0
rudder_max_deg: 30.0
throttle_min_norm: 0.0
throttle_max_norm: 1.0
pitch_min_deg: -25.0
pitch_max_deg: 20.0
pitch_rate_max_deg_s: 30.0
roll_max_deg: 45.0
roll_rate_max_deg_s: 60.0
