#!/usr/bin/env bash
# Regenerate the chapter 5 figures in docs/figures/ (ch5-*.png) from a fresh run of
# scenarios/thesis/ch5_bbo_landing.yaml, and print each logged BBO plan's figures (the numbers
# quoted in docs/planning-bbo.md). PYTHON overrides the interpreter (default .venv/bin/python).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-.venv/bin/python}
export PYTHONPATH=$PWD${PYTHONPATH:+:$PYTHONPATH}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$PY" -m harness run scenarios/thesis/ch5_bbo_landing.yaml --out "$out/ch5.mcap" "$@"
"$PY" -m harness replay "$out/ch5.mcap" --plots "$out/plots" > /dev/null
for f in fig5_6_scene fig5_7_profile fig5_12_pitch fig5_13_altitude_speed \
         fig5_14_elevator_throttle fig5_convergence; do
  cp "$out/plots/$f.png" "docs/figures/ch5-$f.png"
  echo "docs/figures/ch5-$f.png"
done
"$PY" - "$out/ch5.mcap" <<'PYEOF'
import json
import sys

from mcap.reader import make_reader

with open(sys.argv[1], "rb") as f:
    for _, _, m in make_reader(f).iter_messages(topics=["/planner"]):
        p = json.loads(m.data)
        dp = p["dp_cost_m"]
        gap = "" if dp is None else f", DP {dp:.1f} m ({100 * (p['cost_m'] / dp - 1):+.3f} %)"
        zones = ", ".join(
            f"{z['icao']:06X} at ({z['centre_m'][0]:.0f}, {z['centre_m'][1]:.0f}) m"
            for z in p["zones"]
        )
        print(
            f"plan {p['index'] + 1} at {p['t_s']:.1f} s: {p['start_alt_m']:.0f} m -> "
            f"{p['goal_alt_m']:.0f} m around {zones}: cost {p['cost_m']:.1f} m{gap}; "
            f"restarts {', '.join(f'{c:.0f}' for c in p['restart_costs_m'])} m"
        )
PYEOF
