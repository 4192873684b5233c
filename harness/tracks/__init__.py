"""Intruder tracks estimated from ADS-B reports: one constant-velocity Kalman filter per ICAO."""
