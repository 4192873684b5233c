"""The figures of ``docs/results/README.md``, drawn from ``results.json`` alone."""

from pathlib import Path
from typing import Any

from harness.reproduce.ch6_1_tables import THESIS_6_1
from harness.reproduce.document import (
    BOX_FAR_M,
    BOX_NEAR_M,
    CENTRELINE_MAX_M,
    D_SAFE_CH4_M,
    SINK_MAX_MPS,
    THESIS_TABLE_4_1_M,
)


def _figure(width: float = 8.0, height: float = 4.5, ncols: int = 1) -> tuple[Any, Any]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(1, ncols, figsize=(width, height), constrained_layout=True)


def _save(fig: Any, path: Path) -> None:
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=110)
    plt.close(fig)


def ch4_noise(r: dict[str, Any], path: Path) -> None:
    """Closest approach of every noisy seed per scenario, Table 4.1's beside, D_safe."""
    fig, ax = _figure()
    runs = r["noise"]["runs"]
    for i, (n, v) in enumerate(runs.items()):
        ax.scatter([i] * len(v["min_3d_m"]), v["min_3d_m"], s=14, color="tab:blue",
                   label="ours, with noise" if i == 0 else None)  # fmt: skip
        ax.scatter([i + 0.15], [r["table_4_1"][n]["with_sa_m"]], marker="D", color="tab:green",
                   label="ours, file seed" if i == 0 else None)  # fmt: skip
        ax.scatter([i - 0.15], [THESIS_TABLE_4_1_M[n]], marker="x", color="k",
                   label="thesis (Table 4.1)" if i == 0 else None)  # fmt: skip
    ax.axhline(D_SAFE_CH4_M, color="tab:red", ls="--", label="D_safe")
    ax.set_xticks(range(len(runs)), list(runs))
    ax.set_ylabel("closest approach [m]")
    ax.set_title("Chapter 4: closest approach with sense and avoid")
    ax.legend(loc="best", fontsize=8)
    _save(fig, path)


def ch6_1_tracking(r: dict[str, Any], path: Path) -> None:
    """Time within the thesis's bands, lenient and strict, beside the thesis's."""
    fig, ax = _figure(7.0, 4.0)
    t = r["tracking"]
    keys = (("x within ±0.35 m", "x_within_0_35_m_fraction"),
            ("y within ±0.8 m", "y_within_0_8_m_fraction"))  # fmt: skip
    width = 0.25
    for j, (label, values) in enumerate(
        (
            ("lenient", [t["lenient"][k] for _, k in keys]),
            ("strict", [t["strict"][k] for _, k in keys]),
            ("thesis", [THESIS_6_1[k] for _, k in keys]),
        )
    ):
        ax.bar([i + (j - 1) * width for i in range(len(keys))], [100 * v for v in values],
               width, label=label)  # fmt: skip
    ax.set_xticks(range(len(keys)), [k for k, _ in keys])
    ax.set_ylabel("time within the band [%]")
    ax.set_ylim(0, 100)
    ax.set_title(f"Chapter 6.1: path following (seed {r['seed']})")
    ax.legend()
    _save(fig, path)


def landings(r: dict[str, Any], path: Path) -> None:
    """Touchdown dispersion against the autoland box, and the sink rates."""
    import matplotlib.patches as patches

    fig, (ax, bx) = _figure(11.0, 4.5, 2)
    scenarios = [k for k in r if k != "variants"]
    before = (r.get("variants") or {}).get("flare_12m_glide_path_aim", {})
    for i, n in enumerate(scenarios):
        colour = f"C{i}"
        for d, older in ((r[n], False), (before.get(n), True)):
            if d is None:
                continue
            aim = d["aim_point_m"] or 0.0
            pts = [
                (aim + a, c, s)
                for a, c, s, o in zip(d["aim_point_distance_m"], d["centreline_offset_m"],
                                      d["sink_rate_mps"], d["outcome"], strict=True)
                if o == "landed"
            ]  # fmt: skip
            style = {"facecolors": "none", "edgecolors": colour} if older else {"color": colour}
            label = f"{n}, before (12 m flare, glide path to the aim point)" if older else n
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=16, label=label, **style)
            bx.scatter([i + (0.2 if older else 0.0)] * len(pts), [p[2] for p in pts], s=16,
                       **style)  # fmt: skip
    ax.add_patch(patches.Rectangle((BOX_NEAR_M, -CENTRELINE_MAX_M), BOX_FAR_M - BOX_NEAR_M,
                                   2 * CENTRELINE_MAX_M, fill=False, ec="tab:red", ls="--",
                                   label="autoland box"))  # fmt: skip
    ax.set_xlabel("touchdown beyond the threshold [m]")
    ax.set_ylabel("off the centreline, right positive [m]")
    ax.legend(fontsize=8)
    ax.set_title("Touchdown dispersion")
    bx.axhline(SINK_MAX_MPS, color="tab:red", ls="--")
    bx.set_xticks(range(len(scenarios)), scenarios, fontsize=8)
    bx.set_ylabel("sink rate at touchdown [m/s]")
    bx.set_title("Sink rate")
    _save(fig, path)


def draw(results: dict[str, Any], folder: Path) -> list[str]:
    """Every figure whose experiment is present; returns their file names."""
    made = []
    for key, name, fn in (
        ("ch4", "ch4_noise.png", ch4_noise),
        ("ch6_1", "ch6_1_tracking.png", ch6_1_tracking),
        ("landings", "landings.png", landings),
    ):
        if key in results:
            fn(results[key], folder / name)
            made.append(name)
    return made
