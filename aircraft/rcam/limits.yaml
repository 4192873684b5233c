# Limits of the GARTEUR RCAM, in degrees (harness/world/limits.py converts to radians).
# Surfaces and throttles: Magni, Bennani & Terlouw 1997, GARTEUR/TP-088-3, p. 20; they are
# also the ends of the normalised commands in rcam.xml (tests/world/test_limits.py checks).
# States: the thesis, chapter 3 and Table 6.1 (it also writes roll +-23 deg; Table 6.1's
# +-25 deg is used).
source: "GARTEUR/TP-088-3 p. 20 (surfaces, throttles); thesis ch. 3 and Table 6.1 (states)"
aileron_max_deg: 25.0          # delta_A, +-25
elevator_min_deg: -25.0        # tailplane delta_T, trailing edge up
elevator_max_deg: 10.0         # tailplane delta_T, trailing edge down
rudder_max_deg: 30.0           # delta_R, +-30
throttle_min_norm: 0.0
throttle_max_norm: 1.0
throttle_min_deg: 0.5          # delta_th per engine
throttle_max_deg: 10.0
pitch_min_deg: -25.0
pitch_max_deg: 30.0
pitch_rate_max_deg_s: 5.0
roll_max_deg: 25.0
roll_rate_max_deg_s: 3.0
