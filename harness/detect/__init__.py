"""Conflict detection: closest point of approach, conflict probability and the conflict set.

Everything here reads *perceived* intruder states (tracks), never the truth.
"""
