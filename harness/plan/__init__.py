"""Planning: from the perceived conflicts to a new reference (heading, altitude, path)."""
