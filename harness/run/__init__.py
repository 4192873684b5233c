"""Running a scenario headless: the loop, its summary, and its pass criteria."""
