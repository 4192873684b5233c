"""Run metrics: separations, closest approaches, NMAC, pilot tracking errors, pass criteria."""
